# Builds one Arduino sketch for the Uno the way the Arduino IDE 1.8 does
# (platform.txt of Debian's arduino-core-avr: avr-gcc, -std=gnu++11, -Os,
# section GC), but with our code under warnings-as-errors, then prints the
# flash and RAM use against the Uno's limits (boards.txt: 32256 bytes of
# flash, 2048 of SRAM). FAILS if MAX_PERCENT is set and either use reaches it.
#
# -DAVR_GCC -DAVR_GXX -DAVR_SIZE -DARDUINO_AVR=<.../hardware/arduino/avr>
# -DLIBRARY=<assembled adrc library> -DSKETCH=<name under examples/>
# -DOUT=<build dir> [-DLIBS=Wire;...] [-DMAX_PERCENT=50]
set(mcu -mmcu=atmega328p -DF_CPU=16000000L -DARDUINO=10807 -DARDUINO_AVR_UNO -DARDUINO_ARCH_AVR)
set(core_dir ${ARDUINO_AVR}/cores/arduino)
set(inc -I${core_dir} -I${ARDUINO_AVR}/variants/standard -I${LIBRARY}/src)
foreach(lib IN LISTS LIBS)
  list(APPEND inc -I${ARDUINO_AVR}/libraries/${lib}/src)
endforeach()
set(cflags -c -g -Os -w -std=gnu11 -ffunction-sections -fdata-sections)
# avr-gcc 5.4's <float.h> defines DECIMAL_DIG for C99 only, not for C++11 (a
# later GCC fix); Debian's arduino-core-avr 1.8.7 WString.cpp needs it.
set(cxxflags -c -g -Os -w -std=gnu++11 -fpermissive -fno-exceptions -ffunction-sections -fdata-sections
    -fno-threadsafe-statics -DDECIMAL_DIG=__DECIMAL_DIG__)
# The sketch and the adrc headers: the IDE's flags plus our warnings as errors.
set(ourflags -c -g -Os -std=gnu++11 -fno-exceptions -ffunction-sections -fdata-sections
    -fno-threadsafe-statics -Wall -Wextra -Wshadow -Werror)

file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT}/core ${OUT}/libs)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}${err}")
  endif()
endfunction()

set(objects)
file(GLOB core_c ${core_dir}/*.c)
file(GLOB core_cpp ${core_dir}/*.cpp)
file(GLOB core_s ${core_dir}/*.S)
set(lib_c)
set(lib_cpp)
foreach(lib IN LISTS LIBS)
  file(GLOB_RECURSE c ${ARDUINO_AVR}/libraries/${lib}/src/*.c)
  file(GLOB_RECURSE cpp ${ARDUINO_AVR}/libraries/${lib}/src/*.cpp)
  list(APPEND lib_c ${c})
  list(APPEND lib_cpp ${cpp})
endforeach()
foreach(src IN LISTS core_c lib_c)
  get_filename_component(n ${src} NAME)
  run(${AVR_GCC} ${cflags} ${mcu} ${inc} ${src} -o ${OUT}/core/${n}.o)
  list(APPEND objects ${OUT}/core/${n}.o)
endforeach()
foreach(src IN LISTS core_cpp lib_cpp)
  get_filename_component(n ${src} NAME)
  run(${AVR_GXX} ${cxxflags} ${mcu} ${inc} ${src} -o ${OUT}/core/${n}.o)
  list(APPEND objects ${OUT}/core/${n}.o)
endforeach()
foreach(src IN LISTS core_s)
  get_filename_component(n ${src} NAME)
  run(${AVR_GCC} -c -g -x assembler-with-cpp ${mcu} ${inc} ${src} -o ${OUT}/core/${n}.o)
  list(APPEND objects ${OUT}/core/${n}.o)
endforeach()

# The sketch: the IDE prepends #include <Arduino.h> (our sketches declare
# every function before its use, so no prototypes need generating).
set(ino ${LIBRARY}/examples/${SKETCH}/${SKETCH}.ino)
if(NOT EXISTS ${ino})
  message(FATAL_ERROR "no sketch ${ino}")
endif()
file(READ ${ino} text)
file(WRITE ${OUT}/${SKETCH}.ino.cpp "#include <Arduino.h>\n#line 1 \"${SKETCH}.ino\"\n${text}")
run(${AVR_GXX} ${ourflags} ${mcu} ${inc} -I${LIBRARY}/examples/${SKETCH} ${OUT}/${SKETCH}.ino.cpp
    -o ${OUT}/${SKETCH}.ino.o)
run(${AVR_GCC} -w -Os -g -Wl,--gc-sections -mmcu=atmega328p -o ${OUT}/${SKETCH}.elf ${OUT}/${SKETCH}.ino.o
    ${objects} -lm)

execute_process(COMMAND ${AVR_SIZE} -A ${OUT}/${SKETCH}.elf OUTPUT_VARIABLE sizes)
set(text 0)
set(data 0)
set(bss 0)
foreach(sec text data bss)
  if(sizes MATCHES "\n\\.${sec} +([0-9]+)")
    set(${sec} ${CMAKE_MATCH_1})
  endif()
endforeach()
math(EXPR flash "${text} + ${data}")
math(EXPR ram "${data} + ${bss}")
math(EXPR flash_pct "100 * ${flash} / 32256")
math(EXPR ram_pct "100 * ${ram} / 2048")
message(STATUS "${SKETCH}.ino for the Uno: flash ${flash} of 32256 bytes (${flash_pct}%), "
               "static RAM ${ram} of 2048 bytes (${ram_pct}%) [.text ${text}, .data ${data}, .bss ${bss}]")
if(MAX_PERCENT)
  if(NOT flash_pct LESS MAX_PERCENT OR NOT ram_pct LESS MAX_PERCENT)
    message(FATAL_ERROR "${SKETCH}: flash ${flash_pct}% or RAM ${ram_pct}% is not under ${MAX_PERCENT}%")
  endif()
endif()
