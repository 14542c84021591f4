// The bridge's rosserial session (RosserialHost) against the firmware's end (SerialNode, compiled for the
// laptop), wired back to back in memory: negotiation, time sync, messages both ways, oversize refusal.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fleet_mapping/serial_bridge/rosserial_host.h"
#include "robot_logic.h"
#include "serial_node.h"

namespace sb = fleet_mapping::serial_bridge;
namespace fw = firmware;

namespace {

struct BackToBack : fw::Link {
  BackToBack() : node(logic, *this), host(callbacks()) {}
  sb::RosserialHost::Callbacks callbacks() {
    sb::RosserialHost::Callbacks cb;
    cb.write = [this](const uint8_t* d, size_t n) {
      for (size_t i = 0; i < n; ++i) node.onByte(d[i], now_ms);
      node.onQuiet();
    };
    cb.now = [](uint32_t& sec, uint32_t& nsec) { sec = 1797300000u, nsec = 5u; };
    cb.param = [](const std::string& name, std::vector<int32_t>& ints, std::vector<float>& floats) {
      if (name == "speed_timeout_ms") ints.push_back(150);
      if (name == "over_current_amps") floats.push_back(99.0f);  // clamped to 20 by the firmware
    };
    cb.on_topic = [this](const sb::DeviceTopic& t, bool publishes) { (publishes ? published : subscribed).push_back(t.name); };
    cb.on_message = [this](const sb::DeviceTopic& t, const uint8_t* p, size_t n) { messages.push_back({t.name, std::vector<uint8_t>(p, p + n)}); };
    return cb;
  }
  void write(const uint8_t* data, uint16_t n) override {  // the firmware's bytes into the host
    host.feed(data, n, now_ms / 1000.0);
    host.quiet();
  }
  uint32_t now_ms = 3000;
  fw::RobotLogic logic;
  fw::SerialNode node;
  sb::RosserialHost host;
  std::vector<std::string> published, subscribed;
  std::vector<std::pair<std::string, std::vector<uint8_t>>> messages;
};

}  // namespace

TEST(SerialBridge, NegotiatesSyncsTimeAndCarriesMessagesBothWays) {
  BackToBack b;
  b.host.connected(3.0);
  EXPECT_TRUE(b.host.negotiated());
  EXPECT_EQ(b.published.size(), 6u);
  EXPECT_EQ(b.subscribed.size(), 8u);
  EXPECT_EQ(b.host.counters().time_requests, 1u);  // answered: the device is synced
  EXPECT_TRUE(b.node.linkUp(3000));
  uint8_t speed[4];
  rsw_writer w = rsw_writer_on(speed, 4);
  rsw_put_f32(&w, 0.5f);
  std::string why;
  ASSERT_TRUE(b.host.send("robot/motor/left/speed", speed, 4, why)) << why;
  ASSERT_TRUE(b.host.send("robot/motor/right/speed", speed, 4, why)) << why;
  fw::Inputs in;
  in.now_ms = 3010;
  EXPECT_EQ(b.logic.tick(in).duty[fw::kLeft], 255);
  const uint8_t ping = 42;
  ASSERT_TRUE(b.host.send("robot/ping", &ping, 1, why)) << why;
  ASSERT_FALSE(b.messages.empty());
  EXPECT_EQ(b.messages.back().first, "robot/pong");
  EXPECT_EQ(b.messages.back().second, std::vector<uint8_t>{42});
}

TEST(SerialBridge, OversizeAndUnknownMessagesAreRefusedWithAReason) {
  BackToBack b;
  b.host.connected(3.0);
  std::vector<uint8_t> big(500, 7);
  std::string why;
  EXPECT_FALSE(b.host.send("robot/ping", big.data(), big.size(), why));
  EXPECT_NE(why.find("do not fit"), std::string::npos) << why;
  EXPECT_FALSE(b.host.send("robot/no_such_topic", big.data(), 1, why));
  EXPECT_NE(why.find("does not subscribe"), std::string::npos) << why;
  EXPECT_EQ(b.host.counters().refused_out, 2u);
  b.host.disconnected();  // the port went away: nothing is negotiated until it is back
  EXPECT_FALSE(b.host.negotiated());
  EXPECT_FALSE(b.host.send("robot/ping", big.data(), 1, why));
}

// The firmware asks for its fail-safe settings once the link is up; the host's values (clamped) take effect,
// an unknown one keeps its default.
TEST(SerialBridge, TheFirmwareTakesItsFailSafeSettingsFromHostParameters) {
  BackToBack b;
  b.host.connected(3.0);
  fw::Inputs in;
  for (uint32_t t = 3000; t < 3100; t += 10) {
    b.now_ms = t, in.now_ms = t;
    b.node.publish(in, b.logic.tick(in), t);
  }
  EXPECT_EQ(b.host.counters().param_requests, 3u);
  EXPECT_EQ(b.logic.settings().speed_timeout_ms, 150u);
  EXPECT_FLOAT_EQ(b.logic.settings().over_current_amps, 20.0f);
  EXPECT_EQ(b.logic.settings().rc_timeout_ms, fw::Settings().rc_timeout_ms);  // the host has none: default
}
