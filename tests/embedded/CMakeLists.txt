# The runtime core must compile, with warnings as errors and no C++ runtime,
# for the Arduino Uno's ATmega328P (avr-gcc 5.4: C++14) and for a Cortex-M4F.
find_program(AVR_GXX avr-g++ REQUIRED)
find_program(AVR_SIZE avr-size REQUIRED)
find_program(ARM_GXX arm-none-eabi-g++ REQUIRED)
find_program(ARM_SIZE arm-none-eabi-size REQUIRED)

set(src ${CMAKE_CURRENT_SOURCE_DIR}/core_compile.cpp)
set(inc -I${PROJECT_SOURCE_DIR}/include)
set(strict -std=c++14 -Os -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wdouble-promotion -Werror -fno-exceptions -fno-rtti)

add_test(NAME EmbeddedCompile.Atmega328p
  COMMAND ${CMAKE_COMMAND}
    -DCOMPILER=${AVR_GXX} -DSIZE=${AVR_SIZE} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/core_avr.elf
    "-DFLAGS=-mmcu=atmega328p;${strict};${inc};${src}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cross_compile.cmake)
add_test(NAME EmbeddedCompile.CortexM4F
  COMMAND ${CMAKE_COMMAND}
    -DCOMPILER=${ARM_GXX} -DSIZE=${ARM_SIZE} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/core_m4f.elf
    "-DFLAGS=-mcpu=cortex-m4;-mthumb;-mfloat-abi=hard;-mfpu=fpv4-sp-d16;--specs=nosys.specs;${strict};${inc};${src}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cross_compile.cmake)

# ---- Generated gains: cmake/arduino.cmake (adrc design --emit-header) -------
set(gen ${ADRC_FIRMWARE_GEN})
set(iwp_gains ${ADRC_IWP_GAINS})
set(cs_gains ${ADRC_CASE_STUDY_GAINS})

# ---- PIL firmware: the core + a generated header, for the ATmega328P ---------
file(GLOB core_headers ${PROJECT_SOURCE_DIR}/include/adrc/core/*.hpp)
set(avr_fw_flags -mmcu=atmega328p -DF_CPU=16000000UL ${strict} -ffunction-sections -fdata-sections
    -Wl,--gc-sections ${inc} -I${gen})
set(pil_fw)
foreach(plant case_study iwp)
  if(plant STREQUAL "iwp")
    set(hdr ${iwp_gains})
    set(ns embedded_iwp_1_20)
  else()
    set(hdr ${cs_gains})
    set(ns embedded_case_study_diag_1_10)
  endif()
  get_filename_component(hname ${hdr} NAME)
  set(elf ${CMAKE_CURRENT_BINARY_DIR}/pil_${plant}.elf)
  add_custom_command(OUTPUT ${elf}
    COMMAND ${AVR_GXX} ${avr_fw_flags} -DADRC_PIL_GAINS="${hname}" -DADRC_PIL_NS=${ns}
            ${CMAKE_CURRENT_SOURCE_DIR}/pil/pil_firmware.cpp -o ${elf}
    COMMAND ${AVR_SIZE} ${elf}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pil/pil_firmware.cpp ${hdr} ${core_headers} VERBATIM)
  list(APPEND pil_fw ${elf})
endforeach()
add_custom_target(adrc_pil_firmware ALL DEPENDS ${pil_fw})
add_dependencies(adrc_pil_firmware adrc_embedded_gains)

# ---- PIL harness: simavr runs the firmware, the host simulates the plant -----
# (Debian's libsimavr-dev; its simavr.pc needs a libelf.pc that no package it
# depends on ships, so the library is found directly.)
find_path(SIMAVR_INCLUDE_DIR sim_avr.h PATH_SUFFIXES simavr REQUIRED)
find_library(SIMAVR_LIBRARY NAMES simavr REQUIRED)
add_executable(pil_harness pil/pil_harness.cpp)
target_include_directories(pil_harness SYSTEM PRIVATE ${SIMAVR_INCLUDE_DIR})
target_link_libraries(pil_harness PRIVATE adrc::codegen adrc::sim ${SIMAVR_LIBRARY})
target_compile_options(pil_harness PRIVATE ${ADRC_WARNINGS})
add_dependencies(pil_harness adrc_pil_firmware)

add_test(NAME EmbeddedPil.CaseStudy
  COMMAND pil_harness case_study ${CMAKE_CURRENT_BINARY_DIR}/pil_case_study.elf
          ${PROJECT_SOURCE_DIR}/scenarios/embedded_case_study.toml "diag(1,10)" 5)
add_test(NAME EmbeddedPil.Iwp
  COMMAND pil_harness iwp ${CMAKE_CURRENT_BINARY_DIR}/pil_iwp.elf
          ${PROJECT_SOURCE_DIR}/scenarios/embedded_iwp.toml "[1,20]" 5)
# The same loops with sensor and actuator faults (pil_harness.cpp: pil_faults).
add_test(NAME EmbeddedPil.CaseStudyFaults
  COMMAND pil_harness case_study ${CMAKE_CURRENT_BINARY_DIR}/pil_case_study.elf
          ${PROJECT_SOURCE_DIR}/scenarios/embedded_case_study.toml "diag(1,10)" 3 faults)
add_test(NAME EmbeddedPil.IwpFaults
  COMMAND pil_harness iwp ${CMAKE_CURRENT_BINARY_DIR}/pil_iwp.elf
          ${PROJECT_SOURCE_DIR}/scenarios/embedded_iwp.toml "[1,20]" 3 faults)
# Manual, track, engage and a rate limit (issue 27; pil_harness.cpp: "transfer").
add_test(NAME EmbeddedPil.CaseStudyTransfer
  COMMAND pil_harness case_study ${CMAKE_CURRENT_BINARY_DIR}/pil_case_study.elf
          ${PROJECT_SOURCE_DIR}/scenarios/embedded_case_study.toml "diag(1,10)" 3 transfer)
set_tests_properties(EmbeddedPil.CaseStudy EmbeddedPil.Iwp EmbeddedPil.CaseStudyFaults EmbeddedPil.IwpFaults
  EmbeddedPil.CaseStudyTransfer PROPERTIES TIMEOUT 300)

# ---- The same PIL on a Cortex-M4F in qemu-system-arm -------------------------
add_subdirectory(cortexm)

# ---- Arduino library: the zip (cmake/arduino.cmake), unpacked as a user would -
# EmbeddedArduino.Zip checks the zip's layout (the Library Manager's: one folder
# adrc/ with library.properties, keywords.txt, src/, examples/<name>/<name>.ino
# and each example's generated gains; the core headers as include/adrc/core has
# them; both manifests at the project's version) and unpacks it; the sketches
# are then compiled from the unpacked copy.
set(unzipped ${CMAKE_CURRENT_BINARY_DIR}/arduino_zip)
add_test(NAME EmbeddedArduino.Zip
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_arduino_zip.py ${ADRC_ARDUINO_ZIP} ${PROJECT_VERSION}
          ${PROJECT_SOURCE_DIR} ${unzipped})
set_tests_properties(EmbeddedArduino.Zip PROPERTIES FIXTURES_SETUP ArduinoZip)
# The zip's library.json against PlatformIO's published manifest schema
# (schema/README.md: where it is from, and what this check does not show).
add_test(NAME EmbeddedArduino.PlatformioManifest
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_platformio_manifest.py
          ${CMAKE_CURRENT_SOURCE_DIR}/schema/platformio-library.json ${ADRC_ARDUINO_ZIP} ${PROJECT_VERSION})

# The example sketches for the Uno against Debian's Arduino AVR core, from the
# unpacked zip.
find_program(AVR_GCC avr-gcc REQUIRED)
find_path(ARDUINO_AVR cores/arduino/Arduino.h PATHS /usr/share/arduino/hardware/arduino/avr REQUIRED
          NO_DEFAULT_PATH)
foreach(sketch iwp case_study)
  set(libs "")
  set(limit "")
  if(sketch STREQUAL "iwp")
    set(libs Wire)
    set(limit -DMAX_PERCENT=50)  # issue 4: the IWP sketch under 50 % flash and RAM
  endif()
  add_test(NAME EmbeddedArduino.${sketch}
    COMMAND ${CMAKE_COMMAND} -DAVR_GCC=${AVR_GCC} -DAVR_GXX=${AVR_GXX} -DAVR_SIZE=${AVR_SIZE}
      -DARDUINO_AVR=${ARDUINO_AVR} -DLIBRARY=${unzipped}/adrc -DSKETCH=${sketch} "-DLIBS=${libs}" ${limit}
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/sketch_${sketch}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/build_sketch.cmake)
  set_tests_properties(EmbeddedArduino.${sketch} PROPERTIES FIXTURES_REQUIRED ArduinoZip)
endforeach()

# ---- Cycles per step on the ATmega328P (bench/avr) --------------------------
add_subdirectory(${PROJECT_SOURCE_DIR}/bench/avr ${PROJECT_BINARY_DIR}/bench/avr)
