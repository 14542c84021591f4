# The tracked robot's firmware for the ATmega2560 (Arduino Mega 2560, 16 MHz). Its own project, built with
# -DCMAKE_TOOLCHAIN_FILE=cmake/avr-gcc.cmake (the package build does this when avr-gcc is there).
# The logic (logic/) and the wire protocol (protocol/) also build on the laptop for the gtests.
cmake_minimum_required(VERSION 3.13)
project(tracked_robot_firmware C CXX)

set(MCU atmega2560 CACHE STRING "AVR part")
set(F_CPU 16000000 CACHE STRING "clock, Hz")
set(BAUD 115200 CACHE STRING "serial link, baud")

# One image per line speed: tracked_robot.elf at BAUD, tracked_robot_57600.elf for the slower link; and
# tracked_robot_test_hooks.elf (FIRMWARE_TEST_HOOKS: robot/debug/hang) for the watchdog's simavr test only.
function(firmware_image name baud)
  add_executable(${name}.elf avr/main.cpp avr/board.cpp logic/robot_logic.cpp logic/serial_node.cpp)
  target_include_directories(${name}.elf PRIVATE logic protocol avr)
  target_compile_definitions(${name}.elf PRIVATE F_CPU=${F_CPU}UL BAUD=${baud}UL ${ARGN})
  target_compile_options(${name}.elf PRIVATE -mmcu=${MCU} -Os -std=gnu++14 -fno-exceptions -fno-rtti
    -fno-threadsafe-statics -ffunction-sections -fdata-sections -Wall -Wextra)
  target_link_options(${name}.elf PRIVATE -mmcu=${MCU} -Wl,--gc-sections)
  add_custom_command(TARGET ${name}.elf POST_BUILD
    COMMAND ${AVR_OBJCOPY} -O ihex -R .eeprom ${name}.elf ${name}.hex
    COMMAND ${AVR_SIZE} ${name}.elf
    COMMENT "${name}.hex for avrdude; flash and RAM use")
endfunction()

firmware_image(tracked_robot ${BAUD})
firmware_image(tracked_robot_57600 57600)
firmware_image(tracked_robot_test_hooks ${BAUD} FIRMWARE_TEST_HOOKS)
