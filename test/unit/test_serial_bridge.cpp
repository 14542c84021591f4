// The bridge's rosserial session (RosserialHost) against the firmware's end (SerialNode, compiled for the
// laptop), wired back to back in memory: negotiation, time sync, messages both ways, oversize refusal.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "fleet_mapping/serial_bridge/rosserial_host.h"
#include "fleet_mapping/serial_bridge/rosserial_port.h"
#include "helpers/wire_helpers.h"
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
      if (name == "over_current_amps") floats.push_back(99.0f);  // clamped to the sensors' 5 A by the firmware
    };
    cb.on_topic = [this](const sb::DeviceTopic& t, bool publishes) { (publishes ? published : subscribed).push_back(t.name); };
    cb.on_message = [this](const sb::DeviceTopic& t, const uint8_t* p, size_t n) { messages.push_back({t.name, std::vector<uint8_t>(p, p + n)}); };
    cb.on_lost = [this](const std::string& why) { lost.push_back(why); };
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
  std::vector<std::string> published, subscribed, lost;
  std::vector<std::pair<std::string, std::vector<uint8_t>>> messages;
};

}  // namespace

TEST(SerialBridge, NegotiatesSyncsTimeAndCarriesMessagesBothWays) {
  BackToBack b;
  b.host.connected(3.0);
  EXPECT_TRUE(b.host.negotiated());
  EXPECT_EQ(b.published.size(), 7u);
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

// rosserial's buffer rule: a payload as large as the TopicInfo's buffer_size goes through, one byte more is
// refused (the frame's 8 bytes do not count); the firmware announces what its frame buffer leaves for a payload.
TEST(SerialBridge, APayloadThatExactlyFillsTheDeclaredBufferIsSentOneMoreIsRefused) {
  BackToBack b;
  b.host.connected(3.0);
  const int32_t size = b.host.subscribers().at("robot/ping").buffer_size;
  EXPECT_EQ(size, fw::kRxBytes - RSW_OVERHEAD);
  std::vector<uint8_t> fill(static_cast<size_t>(size), 1);
  std::string why;
  EXPECT_TRUE(b.host.send("robot/ping", fill.data(), fill.size(), why)) << why;
  EXPECT_EQ(b.node.counters().oversize, 0u) << "the firmware could not hold what it declared";
  EXPECT_EQ(b.node.counters().frames, 1u + 1u + 1u);  // topic request, time reply, this one
  fill.push_back(1);
  EXPECT_FALSE(b.host.send("robot/ping", fill.data(), fill.size(), why));
  EXPECT_EQ(b.host.counters().refused_out, 1u);
}

// A device that stops asking for the time is negotiated again after the sync timeout; one that sends on a topic
// id it never announced (it reset) at once.
TEST(SerialBridge, ASilentOrResetDeviceIsNegotiatedAgain) {
  BackToBack b;  // the host's sync timeout: 5 s
  const std::vector<std::string>& lost = b.lost;
  b.host.connected(3.0);
  ASSERT_TRUE(b.host.negotiated());
  b.host.tick(7.9);
  EXPECT_TRUE(b.host.synced(7.9)) << "lost before the 5 s sync timeout";
  const size_t published = b.published.size();
  b.host.tick(8.1);  // 5.1 s without a time request: asked again, and the firmware answers at once
  ASSERT_EQ(lost.size(), 1u);
  EXPECT_NE(lost[0].find("no time request"), std::string::npos) << lost[0];
  EXPECT_EQ(b.published.size(), 2 * published) << "its topics were not asked for again";
  EXPECT_EQ(b.host.counters().renegotiations, 1u);
  const uint8_t frame[] = {0xFF, 0xFE, 0x01, 0x00, 0xFE, 0xC8, 0x00, 0x07, 0x30};  // topic id 200, never announced
  b.host.feed(frame, sizeof frame, 9.5);
  b.host.quiet();
  EXPECT_EQ(lost.size(), 2u);
  EXPECT_TRUE(b.host.negotiated());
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
  EXPECT_FLOAT_EQ(b.logic.settings().over_current_amps, fw::kSensorRangeAmps);
  EXPECT_EQ(b.logic.settings().rc_timeout_ms, fw::Settings().rc_timeout_ms);  // the host has none: default
}

namespace {

// Bytes the far end of a pty receives within timeout_s.
std::vector<uint8_t> readFor(int fd, double timeout_s) {
  std::vector<uint8_t> got;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 20) <= 0) continue;
    uint8_t buf[256];
    const ssize_t n = read(fd, buf, sizeof buf);
    if (n > 0) got.insert(got.end(), buf, buf + n);
  }
  return got;
}

}  // namespace

// On a real port (a pty): the host asks for topics when it opens the port and says goodbye (TX stop) as it
// closes; the goodbye reaches the device before the port is shut.
TEST(SerialBridge, OnAPortTheHostAsksForTopicsAndSaysGoodbyeOnTheWayOut) {
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(grantpt(master), 0);
  ASSERT_EQ(unlockpt(master), 0);
  const std::string slave = ptsname(master);
  auto port = std::make_unique<sb::RosserialPort>(slave, 115200, 0.1, sb::RosserialHost::Callbacks{});
  port->start();
  const std::vector<uint8_t> request = {0xFF, 0xFE, 0x00, 0x00, 0xFF, 0x00, 0x00, 0xFF}, stop = {0xFF, 0xFE, 0x00, 0x00, 0xFF, 0x0B, 0x00, 0xF4};
  const std::vector<uint8_t> opened = readFor(master, 0.5);
  ASSERT_GE(opened.size(), request.size());
  EXPECT_TRUE(std::equal(request.begin(), request.end(), opened.begin())) << "no topic request on opening";
  port.reset();  // the host goes away
  const std::vector<uint8_t> bye = readFor(master, 0.3);
  EXPECT_NE(std::search(bye.begin(), bye.end(), stop.begin(), stop.end()), bye.end()) << "no TX stop: " << bye.size() << " bytes";
  close(master);
}

namespace {

// A host fed by hand as a stock device would feed it: its announcements and messages, and what it sends back.
struct HandFedHost {
  HandFedHost() : host(callbacks()), out(1024) {}
  sb::RosserialHost::Callbacks callbacks() {
    sb::RosserialHost::Callbacks cb;
    cb.write = [this](const uint8_t* d, size_t n) { out.feed(d, n); };
    cb.on_service = [this](const sb::DeviceService& s) { services.push_back(s); };
    cb.on_service_message = [this](const sb::DeviceService& s, const uint8_t* p, size_t n) {
      service_messages.push_back({s.name, fm_test::Bytes(p, p + n)});
    };
    return cb;
  }
  void announce(uint16_t kind, uint16_t id, const char* name, const char* md5, int32_t buffer = 64) {
    uint8_t b[200];
    rsw_writer w = rsw_writer_on(b, sizeof b);
    rsw_put_topic_info(&w, id, name, "std_srvs/SetBool", md5, buffer);
    feed(kind, fm_test::Bytes(b, b + w.len));
  }
  void feed(uint16_t topic, const fm_test::Bytes& payload) {
    const fm_test::Bytes f = fm_test::frame(topic, payload);
    host.feed(f.data(), f.size(), 1.0);
    host.quiet();
  }
  sb::RosserialHost host;
  fm_test::FrameCollector out;
  std::vector<sb::DeviceService> services;
  std::vector<std::pair<std::string, fm_test::Bytes>> service_messages;
};

}  // namespace

// rosserial's service halves: a server's request subscriber (3) and response publisher (2), a client's request
// publisher (4) and response subscriber (5). Each service is reported once, when both halves are known; what
// the device sends on a service's id comes out as that service's message, and what goes to it uses the other id.
TEST(SerialBridge, DeviceServicesBothWaysPassRequestsAndResponses) {
  HandFedHost h;
  h.host.connected(1.0);
  h.announce(RSW_ID_SERVICE_SERVER + RSW_ID_SUBSCRIBER, 120, "dev/set", "req-md5", 16);
  EXPECT_TRUE(h.services.empty()) << "reported with one half only";
  h.announce(RSW_ID_SERVICE_SERVER + RSW_ID_PUBLISHER, 121, "dev/set", "res-md5");
  h.announce(RSW_ID_SERVICE_CLIENT + RSW_ID_PUBLISHER, 122, "dev/ask", "ask-req-md5");
  h.announce(RSW_ID_SERVICE_CLIENT + RSW_ID_SUBSCRIBER, 123, "dev/ask", "ask-res-md5", 32);
  ASSERT_EQ(h.services.size(), 2u);
  auto is = [](const sb::DeviceService& s, bool serves, uint16_t to, uint16_t from, const char* req, const char* res) {
    return s.device_serves == serves && s.to_device == to && s.from_device == from && s.request_md5 == req && s.response_md5 == res;
  };
  EXPECT_TRUE(is(h.services[0], true, 120, 121, "req-md5", "res-md5")) << "the device's server: requests go to 120";
  EXPECT_TRUE(is(h.services[1], false, 123, 122, "ask-req-md5", "ask-res-md5")) << "the device's client: responses go to 123";

  std::string why;
  const uint8_t request = 1;
  ASSERT_TRUE(h.host.sendService("dev/set", &request, 1, why)) << why;
  ASSERT_FALSE(h.out.got.empty());
  EXPECT_EQ(h.out.got.back().topic, 120);
  EXPECT_EQ(h.out.got.back().payload, fm_test::Bytes{1});
  h.feed(121, {1, 0, 0, 0, 0});  // the device's response
  h.feed(122, {});               // the device calls dev/ask
  ASSERT_EQ(h.service_messages.size(), 2u);
  EXPECT_EQ(h.service_messages[0].first, "dev/set");
  EXPECT_EQ(h.service_messages[0].second.size(), 5u);
  EXPECT_EQ(h.service_messages[1].first, "dev/ask");
  EXPECT_EQ(h.host.counters().unknown_topic, 0u);

  const std::vector<uint8_t> too_big(17, 0);
  EXPECT_FALSE(h.host.sendService("dev/set", too_big.data(), too_big.size(), why));
  EXPECT_NE(why.find("16-byte buffer"), std::string::npos) << why;
  EXPECT_FALSE(h.host.sendService("dev/none", &request, 1, why));
  EXPECT_NE(why.find("no service"), std::string::npos) << why;
  h.host.disconnected();
  EXPECT_FALSE(h.host.sendService("dev/set", &request, 1, why)) << "a service outlived its session";
}
