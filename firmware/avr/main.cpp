// The tracked robot's firmware: drivers up, then the loop: bytes from the laptop into the rosserial node,
// the inputs read, one logic tick, the outputs applied, the state published. It runs the same with or
// without the link (the logic's defaults and fail-safes apply).
#include <avr/interrupt.h>

#include "board.h"
#include "robot_logic.h"
#include "serial_node.h"

namespace {

class UartLink : public firmware::Link {
 public:
  void write(const uint8_t* data, uint16_t n) override { board::uartWrite(data, n); }
};

}  // namespace

int main() {
  board::init();
  sei();
  __asm__ __volatile__("nop");  // simavr can miss the RX interrupt when sei is directly followed by a loop
  static firmware::RobotLogic logic;
  static UartLink link;
  static firmware::SerialNode node(logic, link);
  uint32_t last_byte_ms = 0;
  bool flushed = true;
  for (;;) {
    while (board::uartAvailable()) node.onByte(board::uartRead(), board::millis()), last_byte_ms = board::millis(), flushed = false;
    if (!flushed && board::millis() - last_byte_ms >= 2) node.onQuiet(), flushed = true;  // 2 ms: 20 byte times
    const firmware::Inputs in = board::readInputs();
    const firmware::Outputs out = logic.tick(in);
    board::apply(out);
    node.publish(in, out, in.now_ms);
  }
}
