// The tracked robot's firmware: drivers up, then the loop: bytes from the laptop into the rosserial node,
// the inputs read, one logic tick, the outputs applied, the state published. It runs the same with or
// without the link (the logic's defaults and fail-safes apply). A loop that stalls for 250 ms is reset by the
// watchdog (the motors stop with the reset), and the next boot reports why it started on robot/reset_cause.
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/wdt.h>

#include "board.h"
#include "robot_logic.h"
#include "serial_node.h"

// Read before anything else: after a watchdog reset the watchdog stays on (at 15 ms) until it is turned off.
uint8_t g_reset_flags __attribute__((section(".noinit")));
extern "C" void readResetFlags() __attribute__((naked, used, section(".init3")));
extern "C" void readResetFlags() {
  g_reset_flags = MCUSR;
  MCUSR = 0;
  wdt_disable();
}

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
  node.setResetCause(g_reset_flags);
  wdt_enable(WDTO_250MS);
  uint32_t last_byte_ms = 0;
  bool flushed = true;
  for (;;) {
    wdt_reset();
#ifdef FIRMWARE_TEST_HOOKS
    if (node.hangRequested())
      for (;;) {
      }
#endif
    while (board::uartAvailable()) node.onByte(board::uartRead(), board::millis()), last_byte_ms = board::millis(), flushed = false;
    if (!flushed && board::millis() - last_byte_ms >= 2) node.onQuiet(), flushed = true;  // 2 ms: 20 byte times
    const firmware::Inputs in = board::readInputs();
    const firmware::Outputs out = logic.tick(in);
    board::apply(out);
    node.publish(in, out, in.now_ms);
  }
}
