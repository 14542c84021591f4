// The ATmega2560 board (Arduino Mega 2560 pins): millis, the UART to the laptop, current sensors, R/C
// receiver, button, motor PWM and direction, LEDs. Everything the logic sees goes through Inputs/Outputs.
#ifndef FIRMWARE_BOARD_H
#define FIRMWARE_BOARD_H

#include <stdint.h>

#include "robot_logic.h"

namespace board {

void init();                   // all drivers; interrupts still off
uint32_t millis();
bool uartAvailable();
uint8_t uartRead();
void uartWrite(const uint8_t* data, uint16_t n);  // queued; blocks only when the queue is full
firmware::Inputs readInputs();
void apply(const firmware::Outputs& out);

}  // namespace board

#endif
