// The real firmware (build/firmware/tracked_robot.elf) in simavr through the rig, no ROS: it answers the
// topic request, drives its PWM from speed frames, stops within 250 ms of simulated time when they stop,
// and hands driving to the R/C when the override switch is on; the test-hooks image, its main loop hung, is reset
// by the watchdog, stops its motors and reports "watchdog" as its reset cause; after a reset with the port open
// (through the bridge's core on the pty, real time) its data is back within 2 s; the pty unplugged while the host
// sends at 100 Hz: nothing hangs, the host reopens it and data comes back (how soon is printed: 159-711 ms in three
// runs here with the node's 0.5 s retry; a timing bound belongs in a benchmark, not in this test).
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include <atomic>
#include <mutex>

#include "fleet_mapping/firmware_sim/avr_rig.h"
#include "fleet_mapping/serial_bridge/rosserial_port.h"
#include "helpers/wire_helpers.h"

namespace fs = fleet_mapping::firmware_sim;

namespace {

void waitUntil(const fs::AvrRig& rig, double sim_seconds) {
  while (rig.simulatedSeconds() < sim_seconds) std::this_thread::sleep_for(std::chrono::microseconds(200));
}

void send(fs::AvrRig& rig, uint16_t topic, const std::vector<uint8_t>& payload) {
  const fm_test::Bytes f = fm_test::frame(topic, payload);
  rig.sendToAvr(f.data(), f.size());
}

using fm_test::f32;

fs::AvrRigSettings fast() {
  fs::AvrRigSettings s;
  s.elf = FM_FIRMWARE_ELF;
  s.real_time_factor = 0.0;  // as fast as it goes: the test follows simulated time
  return s;
}

}  // namespace

TEST(FirmwareInSimavr, AnswersTheTopicRequestAndAsksForTheTime) {
  fs::AvrRig rig(fast());
  rig.start();
  waitUntil(rig, 0.3);
  send(rig, RSW_ID_PUBLISHER, {});
  waitUntil(rig, 0.6);
  fm_test::FrameCollector f;
  f.feed(rig.takeFromAvr());
  rsw_parser_flush(&f.parser);
  EXPECT_EQ(f.count(RSW_ID_PUBLISHER), 7u);
  EXPECT_EQ(f.count(RSW_ID_SUBSCRIBER), 8u);
  EXPECT_GE(f.count(RSW_ID_TIME), 1u);
  EXPECT_EQ(f.parser.count.checksum_errors, 0u);
}

TEST(FirmwareInSimavr, SpeedFramesDriveThePwmAndItStopsWithin250msWhenTheyStop) {
  fs::AvrRig rig(fast());
  rig.start();
  waitUntil(rig, 2.2);  // past the boot window
  send(rig, RSW_ID_TIME, std::vector<uint8_t>(8, 0));
  double t = 2.2, last_sent = 0.0;
  for (; t < 2.7; t += 0.05) {  // 20 Hz for 0.5 s
    waitUntil(rig, t);
    send(rig, 100, f32(0.25f)), send(rig, 101, f32(-0.5f));
    last_sent = rig.simulatedSeconds();
  }
  waitUntil(rig, t);
  const fs::RigOutputs driving = rig.outputs();
  EXPECT_NEAR(driving.duty[0], 0.5, 0.01);
  EXPECT_NEAR(driving.duty[1], -1.0, 0.01);
  double stopped_at = -1.0;
  while (rig.simulatedSeconds() < last_sent + 0.6 && stopped_at < 0.0) {
    if (rig.outputs().duty[0] == 0.0 && rig.outputs().duty[1] == 0.0) stopped_at = rig.simulatedSeconds();
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  ASSERT_GT(stopped_at, 0.0) << "the motors never stopped";
  std::printf("motors stopped %.0f ms (simulated) after the last speed frame\n", (stopped_at - last_sent) * 1000.0);
  EXPECT_LE(stopped_at - last_sent, 0.25);
  EXPECT_GE(stopped_at - last_sent, 0.2);  // not before the firmware's 200 ms timeout either
}

TEST(FirmwareInSimavr, TheRcOverrideDrivesFromTheReceiverPulses) {
  fs::AvrRig rig(fast());
  rig.setRcPulse(0, 1750), rig.setRcPulse(1, 1500), rig.setRcPulse(4, 2000);  // half throttle, override on
  rig.start();
  waitUntil(rig, 2.5);
  EXPECT_NEAR(rig.outputs().duty[0], 0.5, 0.03);
  EXPECT_NEAR(rig.outputs().duty[1], 0.5, 0.03);
  EXPECT_EQ(rig.outputs().led[2], 255);  // blue: the R/C drives
  rig.setRcPulse(0, 0), rig.setRcPulse(1, 0);  // the receiver goes quiet
  waitUntil(rig, 2.7);
  EXPECT_EQ(rig.outputs().duty[0], 0.0);
}

namespace {

// The strings a collector got on topic.
std::vector<std::string> stringsOn(const fm_test::FrameCollector& f, uint16_t topic) {
  std::vector<std::string> out;
  for (const fm_test::Received& r : f.got)
    if (r.topic == topic && r.payload.size() >= 4) out.emplace_back(r.payload.begin() + 4, r.payload.end());
  return out;
}

}  // namespace

TEST(FirmwareInSimavr, AHungMainLoopIsResetByTheWatchdogWhichItReports) {
  fs::AvrRigSettings s = fast();
  s.elf = FM_FIRMWARE_TEST_ELF;
  fs::AvrRig rig(s);
  rig.start();
  waitUntil(rig, 2.2);
  send(rig, RSW_ID_PUBLISHER, {}), send(rig, RSW_ID_TIME, std::vector<uint8_t>(8, 0));
  for (double t = 2.3; t < 2.8; t += 0.05) waitUntil(rig, t), send(rig, 100, f32(0.25f)), send(rig, 101, f32(0.25f));
  fm_test::FrameCollector before(512);
  before.feed(rig.takeFromAvr());
  rsw_parser_flush(&before.parser);
  ASSERT_FALSE(stringsOn(before, 126).empty()) << "no reset cause published";
  EXPECT_NE(stringsOn(before, 126).back(), "watchdog");
  EXPECT_GT(rig.outputs().duty[0], 0.0);
  send(rig, 108, {1});  // robot/debug/hang
  waitUntil(rig, 3.2);  // the watchdog's 250 ms, then a boot
  EXPECT_EQ(rig.outputs().duty[0], 0.0) << "the motors kept running after the hang";
  send(rig, RSW_ID_PUBLISHER, {}), send(rig, RSW_ID_TIME, std::vector<uint8_t>(8, 0));
  waitUntil(rig, 4.5);
  fm_test::FrameCollector after(512);
  after.feed(rig.takeFromAvr());
  rsw_parser_flush(&after.parser);
  const std::vector<std::string> causes = stringsOn(after, 126);
  ASSERT_FALSE(causes.empty()) << "the firmware did not come back after the hang";
  EXPECT_EQ(causes.back(), "watchdog");
}

namespace sb = fleet_mapping::serial_bridge;

// The firmware in simavr on a pty in real time, the bridge's core on that pty; last: when robot/current/left came.
struct OnAPty {
  OnAPty(const std::string& tag, double retry_s, double bootloader_s)
      : rig(settings(tag, bootloader_s)), port(rig_link, 115200, retry_s, callbacks()) {
    rig.start();
    port.start();
  }
  fs::AvrRigSettings settings(const std::string& tag, double bootloader_s) {
    fs::AvrRigSettings s = fast();
    s.real_time_factor = 1.0, s.bootloader_s = bootloader_s;
    s.pty_link = rig_link = "/tmp/fm_" + tag + "_test_" + std::to_string(::getpid());
    return s;
  }
  sb::RosserialHost::Callbacks callbacks() {
    sb::RosserialHost::Callbacks cb;
    cb.now = [](uint32_t& sec, uint32_t& nsec) { sec = 1, nsec = 0; };
    cb.on_message = [this](const sb::DeviceTopic& t, const uint8_t*, size_t) {
      if (t.name == "robot/current/left") last = sb::RosserialPort::now();
    };
    return cb;
  }
  // Data later than after within seconds, ticking the port as serial_bridge_node does (10 Hz).
  bool waitFor(double after, double seconds) {
    for (const double end = sb::RosserialPort::now() + seconds; sb::RosserialPort::now() < end && last.load() <= after;)
      port.tick(), std::this_thread::sleep_for(std::chrono::milliseconds(100));
    return last.load() > after;
  }
  std::string rig_link;
  std::atomic<double> last{-1.0};
  fs::AvrRig rig;
  sb::RosserialPort port;
};

TEST(FirmwareInSimavr, AfterADeviceResetWithThePortOpenItsDataIsBackWithin2s) {
  OnAPty p("reset", 0.1, 1.0);  // the Mega's bootloader waits 1 s after a reset
  ASSERT_TRUE(p.waitFor(0.0, 5.0)) << "no data before the reset";
  const double reset_at = sb::RosserialPort::now();
  p.rig.resetDevice();
  p.waitFor(1e18, 0.8);
  EXPECT_LT(p.last.load(), reset_at + 0.2) << "data kept coming: the device did not reset";
  ASSERT_TRUE(p.waitFor(reset_at + 0.9, 4.0)) << "no data within 4 s of the reset";
  std::printf("data back %.0f ms after the reset (1 s of it in the bootloader)\n", (p.last.load() - reset_at) * 1000.0);
  EXPECT_LE(p.last.load() - reset_at, 2.0);
}

TEST(FirmwareInSimavr, UnpluggedWhileTheHostSendsAt100HzNothingHangsAndDataComesBack) {
  OnAPty p("unplug", 0.5, 0.0);  // serial_bridge_node's default retry
  std::atomic<bool> sending{true};
  std::atomic<int> sent{0};
  std::thread publisher([&] {  // a 100 Hz publisher, as a ROS topic into the bridge would be
    uint8_t speed[4] = {0, 0, 0x80, 0x3E};  // 0.25f
    while (sending) {
      {
        std::lock_guard<std::mutex> lock(p.port.mutex());
        std::string why;
        sent += p.port.host().send("robot/motor/left/speed", speed, 4, why);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  ASSERT_TRUE(p.waitFor(0.0, 5.0)) << "no data before the pty went";
  p.rig.dropPty();
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  const int sent_before = sent.load();
  p.rig.restorePty();
  const double back_at = sb::RosserialPort::now();
  const bool back = p.waitFor(back_at, 3.0);
  sending = false;
  publisher.join();  // a send blocked on the dead port would hang here
  ASSERT_TRUE(back) << "no data within 3 s of the pty's return";
  std::printf("data back %.0f ms after the pty returned; %d speed messages sent in all\n", (p.last.load() - back_at) * 1000.0, sent.load());
  EXPECT_GT(sent.load(), sent_before) << "nothing sent after the pty returned";
  EXPECT_GE(p.port.link().reconnects(), 1u) << "the host never saw the pty go";
}
