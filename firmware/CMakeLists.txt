# The tracked robot's firmware for the ATmega2560 (Arduino Mega 2560, 16 MHz). Its own project, built with
# -DCMAKE_TOOLCHAIN_FILE=cmake/avr-gcc.cmake (the package build does this when avr-gcc is there).
# The logic (logic/) and the wire protocol (protocol/) also build on the laptop for the gtests.
cmake_minimum_required(VERSION 3.13)
project(tracked_robot_firmware C CXX)

set(MCU atmega2560 CACHE STRING "AVR part")
set(F_CPU 16000000 CACHE STRING "clock, Hz")
set(BAUD 115200 CACHE STRING "serial link, baud")

add_executable(tracked_robot.elf
  avr/main.cpp
  avr/board.cpp
  logic/robot_logic.cpp
  logic/serial_node.cpp)
target_include_directories(tracked_robot.elf PRIVATE logic protocol avr)
target_compile_definitions(tracked_robot.elf PRIVATE F_CPU=${F_CPU}UL BAUD=${BAUD}UL)
target_compile_options(tracked_robot.elf PRIVATE -mmcu=${MCU} -Os -std=gnu++14 -fno-exceptions -fno-rtti
  -fno-threadsafe-statics -ffunction-sections -fdata-sections -Wall -Wextra)
target_link_options(tracked_robot.elf PRIVATE -mmcu=${MCU} -Wl,--gc-sections)
add_custom_command(TARGET tracked_robot.elf POST_BUILD
  COMMAND ${AVR_OBJCOPY} -O ihex -R .eeprom tracked_robot.elf tracked_robot.hex
  COMMAND ${AVR_SIZE} tracked_robot.elf
  COMMENT "tracked_robot.hex for avrdude; flash and RAM use")
