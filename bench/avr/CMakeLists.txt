# ATmega328P cycle benchmark (issue 4): the firmware bench_firmware.cpp
# (avr-g++, the core + generated gains + the PI^2 loop + the C baseline) and
# bench_fixed.cpp (the fixed-point core with generated headers, 10 kHz and
# 2 kHz case study, + the C baseline) run in simavr by avr_cycles, which
# prints cycles per step. Added from
# tests/embedded (ADRC_EMBEDDED_CHECKS), which defines the generated headers,
# the AVR flags and simavr; CTest runs it once as EmbeddedBench.AvrCycles.
set(bench_elf ${CMAKE_CURRENT_BINARY_DIR}/bench_firmware.elf)
add_custom_command(OUTPUT ${bench_elf}
  COMMAND ${AVR_GCC} -mmcu=atmega328p -std=c99 -Os -Wall -Wextra -Wpedantic -Werror -c
          ${CMAKE_CURRENT_SOURCE_DIR}/baseline_step.c -o ${CMAKE_CURRENT_BINARY_DIR}/baseline_step.o
  COMMAND ${AVR_GXX} ${avr_fw_flags} -I${CMAKE_CURRENT_SOURCE_DIR} -I${PROJECT_SOURCE_DIR}/arduino/adrc/src
          ${CMAKE_CURRENT_SOURCE_DIR}/bench_firmware.cpp ${CMAKE_CURRENT_BINARY_DIR}/baseline_step.o -o ${bench_elf}
  COMMAND ${AVR_SIZE} ${bench_elf}
  DEPENDS bench_firmware.cpp bench_inputs.h baseline_step.c baseline_step.h ${iwp_gains} ${cs_gains} ${core_headers}
          ${PROJECT_SOURCE_DIR}/arduino/adrc/src/adrc_pi2.h VERBATIM)
add_custom_target(adrc_bench_firmware ALL DEPENDS ${bench_elf})

# The fixed-point headers (adrc design --emit-header --fixed-point) and firmware.
set(fixed_cs ${gen}/case_study_fixed.h)
set(fixed_cs10 ${gen}/case_study_10khz_fixed.h)
add_custom_command(OUTPUT ${fixed_cs}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
  COMMAND adrc design ${PROJECT_SOURCE_DIR}/scenarios/embedded_case_study.toml --emit-header ${fixed_cs}
          --fixed-point --y-min -2 --y-max 2
  DEPENDS adrc ${PROJECT_SOURCE_DIR}/scenarios/embedded_case_study.toml VERBATIM)
add_custom_command(OUTPUT ${fixed_cs10}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
  COMMAND adrc design ${PROJECT_SOURCE_DIR}/scenarios/embedded_case_study_10khz.toml --emit-header ${fixed_cs10}
          --fixed-point --y-min -2 --y-max 2
  DEPENDS adrc ${PROJECT_SOURCE_DIR}/scenarios/embedded_case_study_10khz.toml VERBATIM)
set(fixed_elf ${CMAKE_CURRENT_BINARY_DIR}/bench_fixed.elf)
add_custom_command(OUTPUT ${fixed_elf}
  COMMAND ${AVR_GXX} ${avr_fw_flags} -I${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/bench_fixed.cpp
          ${CMAKE_CURRENT_BINARY_DIR}/baseline_step.o -o ${fixed_elf}
  COMMAND ${AVR_SIZE} ${fixed_elf}
  DEPENDS bench_fixed.cpp bench_inputs.h ${bench_elf} ${fixed_cs} ${fixed_cs10} ${cs_gains} ${core_headers} VERBATIM)
add_custom_target(adrc_bench_fixed ALL DEPENDS ${fixed_elf})

add_executable(avr_cycles avr_cycles.cpp)
target_include_directories(avr_cycles PRIVATE ${PROJECT_SOURCE_DIR}/tests/embedded/pil)
target_include_directories(avr_cycles SYSTEM PRIVATE ${SIMAVR_INCLUDE_DIR})
target_link_libraries(avr_cycles PRIVATE ${SIMAVR_LIBRARY})
target_compile_options(avr_cycles PRIVATE ${ADRC_WARNINGS})
add_dependencies(avr_cycles adrc_bench_firmware adrc_bench_fixed)
add_test(NAME EmbeddedBench.AvrCycles COMMAND avr_cycles ${bench_elf} ${fixed_elf})
