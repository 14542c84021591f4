// The firmware's end of the rosserial link: answers the host's topic request with its publishers and
// subscribers, asks for the time every few seconds (rosserial hosts drop a device that stops), turns frames
// on the subscribed topics into RobotLogic calls, and publishes currents, R/C channels, mode and status;
// robot/ping comes straight back as robot/pong (to measure the link); robot/reset_cause says why it last started
// (power-on, external, brown-out, watchdog). Built with FIRMWARE_TEST_HOOKS, robot/debug/hang hangs the main loop
// (the simavr test of the watchdog); never in a robot's image.
// Host-testable: bytes in by onByte, bytes out through a Link.
#ifndef FIRMWARE_SERIAL_NODE_H
#define FIRMWARE_SERIAL_NODE_H

#include <stdint.h>

#include "robot_logic.h"
#include "rosserial_wire.h"

namespace firmware {

class Link {
 public:
  virtual void write(const uint8_t* data, uint16_t n) = 0;
};

struct TopicDef {
  uint16_t id;
  const char* name;
  const char* type;
  const char* md5;
};

enum TopicId : uint16_t {  // subscribers (host -> robot), then publishers (robot -> host)
  kLeftSpeed = 100, kRightSpeed, kMotorCap, kModeCommand, kLedRed, kLedGreen, kLedBlue, kPing, kHang,
  kCurrentLeft = 120, kCurrentRight, kRcTopic, kModeState, kStatus, kPong, kResetCause
};

#ifdef FIRMWARE_TEST_HOOKS
constexpr uint8_t kSubscriberCount = 9;
#else
constexpr uint8_t kSubscriberCount = 8;
#endif
constexpr uint8_t kPublisherCount = 7;

// The AVR's MCUSR reset flags as a word: watchdog, brown-out, external, power-on, jtag (the first set), else unknown.
const char* resetCauseName(uint8_t mcusr);

constexpr uint16_t kRxBytes = 160, kTxBytes = 160;
// The time asked for every 2.5 s, as stock rosserial clients do: rosserial_server drops a device silent for 5 s.
constexpr uint32_t kTimeRequestMs = 2500, kLinkLostMs = 12000;

class SerialNode {
 public:
  SerialNode(RobotLogic& logic, Link& link);
  void onByte(uint8_t b, uint32_t now_ms);
  void onQuiet();                                                  // no byte for a while: flush the parser
  void publish(const Inputs& in, const Outputs& out, uint32_t now_ms);  // call every tick; rates inside
  bool linkUp(uint32_t now_ms) const { return synced_ && now_ms - last_host_ms_ < kLinkLostMs; }
  void setResetCause(uint8_t mcusr) { reset_cause_ = resetCauseName(mcusr); }
  bool hangRequested() const { return hang_requested_; }  // only with FIRMWARE_TEST_HOOKS
  const rsw_counters& counters() const { return parser_.count; }

  static const TopicDef kSubscribers[kSubscriberCount], kPublishers[kPublisherCount];
  static const char* const kParameters[3];  // asked of the host once the link is up (rosserial parameters)

 private:
  static void frameThunk(void* self, uint16_t topic, const uint8_t* payload, uint16_t len);
  void onFrame(uint16_t topic, const uint8_t* payload, uint16_t len);
  void sendTopics();
  void requestTime(uint32_t now_ms);
  void requestParameter(uint32_t now_ms);  // the next of kParameters, once synced
  void onParameter(const uint8_t* payload, uint16_t len);
  void send(uint16_t topic, const rsw_writer& w);
  void sendFloat(uint16_t topic, float v);
  void sendU8(uint16_t topic, uint8_t v);

  RobotLogic& logic_;
  Link& link_;
  uint8_t rx_[kRxBytes], tx_[kTxBytes], payload_[kTxBytes];
  rsw_parser parser_;
  uint32_t now_ms_ = 0, last_host_ms_ = 0, last_time_request_ms_ = 0;
  uint32_t last_current_ms_ = 0, last_rc_ms_ = 0, last_mode_ms_ = 0, last_status_ms_ = 0, last_reset_ms_ = 0;
  const char* reset_cause_ = "unknown";
  bool hang_requested_ = false;
  bool synced_ = false, time_asked_ = false;
  uint8_t param_next_ = 0;        // the next of kParameters to ask for
  bool param_waiting_ = false;
  uint32_t param_asked_ms_ = 0;
  const char* last_status_ = nullptr;
};

}  // namespace firmware

#endif
