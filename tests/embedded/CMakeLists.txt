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
