// The firmware's behaviour on the laptop (firmware/logic): motor cap, the speed fail-safe timer, headless
// entry by the button in the boot window, R/C override and R/C loss, over-current; and its rosserial end:
// the topic negotiation and the topics both ways.
#include <gtest/gtest.h>

#include <cstring>
#include <utility>
#include <vector>

#include "robot_logic.h"
#include "helpers/wire_helpers.h"
#include "serial_node.h"

namespace fw = firmware;

namespace {

// Inputs at time t with the R/C sticks at throttle/steering (us) and the override switch at sw, fresh.
fw::Inputs at(uint32_t t, uint16_t throttle = 1500, uint16_t steering = 1500, uint16_t sw = 1000) {
  fw::Inputs in;
  in.now_ms = t;
  in.rc_us[0] = throttle, in.rc_us[1] = steering, in.rc_us[4] = sw;
  for (auto& a : in.rc_at_ms) a = t;
  return in;
}

void speeds(fw::RobotLogic& l, float left, float right, uint32_t t) {
  l.onSpeed(fw::kLeft, left, t), l.onSpeed(fw::kRight, right, t);
}

}  // namespace

TEST(FirmwareLogic, SpeedsBecomeDutiesWithinTheCap) {
  fw::RobotLogic l;
  speeds(l, 0.25f, -0.5f, 3000);
  fw::Outputs o = l.tick(at(3010));
  EXPECT_EQ(o.duty[fw::kLeft], 127);   // half of full speed (0.5 m/s)
  EXPECT_EQ(o.duty[fw::kRight], -255);
  l.onCap(0.4f);
  o = l.tick(at(3020));
  EXPECT_EQ(o.duty[fw::kLeft], 102);   // 0.4 * 255, both ways
  EXPECT_EQ(o.duty[fw::kRight], -102);
  l.onCap(7.0f);  // out of range: clamped to 1
  speeds(l, 2.0f, 0.0f, 3030);
  EXPECT_EQ(l.tick(at(3040)).duty[fw::kLeft], 255);
  l.onSpeed(fw::kLeft, 0.0f / 0.0f, 3050);  // NaN is ignored
  EXPECT_EQ(l.tick(at(3060)).duty[fw::kLeft], 255);
}

TEST(FirmwareLogic, MotorsStopWhenSpeedCommandsStopWithinTheTimeout) {
  fw::Settings s;
  s.speed_timeout_ms = 200;
  fw::RobotLogic l(s);
  EXPECT_STREQ(l.tick(at(3000)).status, "failsafe: no speed command");  // nothing ever came
  speeds(l, 0.3f, 0.3f, 3000);
  EXPECT_GT(l.tick(at(3200)).duty[fw::kLeft], 0);
  const fw::Outputs late = l.tick(at(3201));
  EXPECT_EQ(late.duty[fw::kLeft], 0);
  EXPECT_EQ(late.duty[fw::kRight], 0);
  EXPECT_STREQ(late.status, "failsafe: no speed command");
  EXPECT_EQ(late.led[0], 255);  // red
  l.onSpeed(fw::kLeft, 0.3f, 3300);  // one side fresh, the other stale: still stopped
  EXPECT_EQ(l.tick(at(3310)).duty[fw::kLeft], 0);
  l.onSpeed(fw::kRight, 0.3f, 3320);
  EXPECT_GT(l.tick(at(3330)).duty[fw::kLeft], 0);
}

TEST(FirmwareLogic, AButtonPressInTheBootWindowEntersHeadlessModeAndThenCyclesModes) {
  fw::RobotLogic l;
  fw::Inputs in = at(500);
  in.button_down = true;
  l.tick(in);
  in.now_ms = 540;  // held past the debounce
  fw::Outputs o = l.tick(in);
  EXPECT_TRUE(o.headless);
  EXPECT_EQ(o.mode, fw::kModeManual);
  o = l.tick(at(600, 2000, 1500));  // released; R/C drives without any link
  EXPECT_EQ(o.duty[fw::kLeft], 255);
  l.onMode(fw::kModeAuto);  // the link cannot take headless mode over
  EXPECT_EQ(l.tick(at(650, 2000, 1500)).mode, fw::kModeManual);
  in = at(5000), in.button_down = true;
  l.tick(in), in.now_ms = 5040;
  EXPECT_EQ(l.tick(in).mode, fw::kModeStopped);
  EXPECT_EQ(l.tick(at(5100, 2000, 1500)).duty[fw::kLeft], 0);
}

TEST(FirmwareLogic, APressAfterTheBootWindowOrABounceDoesNotEnterHeadlessMode) {
  fw::RobotLogic l;
  fw::Inputs in = at(100);
  in.button_down = true;
  l.tick(in);
  in.now_ms = 110, in.button_down = false;  // a 10 ms bounce
  l.tick(in);
  in.now_ms = 200;
  EXPECT_FALSE(l.tick(in).headless);
  in = at(2500), in.button_down = true;
  l.tick(in), in.now_ms = 2600;
  EXPECT_FALSE(l.tick(in).headless);
}

TEST(FirmwareLogic, TheOverrideSwitchHandsDrivingToTheRcAndALostSignalStops) {
  fw::RobotLogic l;
  speeds(l, 0.5f, 0.5f, 3000);
  fw::Outputs o = l.tick(at(3010, 1500, 2000, 2000));  // override on: R/C steers right on the spot
  EXPECT_EQ(o.duty[fw::kLeft], 255);
  EXPECT_EQ(o.duty[fw::kRight], -255);
  EXPECT_EQ(o.led[2], 255);  // blue: R/C
  fw::Inputs lost = at(3300, 1500, 2000, 2000);
  lost.rc_at_ms[0] = lost.rc_at_ms[1] = 3000;  // no pulse for 300 ms: the override lapses to ROS
  EXPECT_EQ(l.tick(lost).duty[fw::kLeft], 0);  // and ROS's speed is stale too
  l.onMode(fw::kModeManual);
  EXPECT_STREQ(l.tick(lost).status, "failsafe: no R/C signal");
  fw::Inputs garbage = at(3350, 3000, 1500);  // a pulse width no receiver sends
  EXPECT_EQ(l.tick(garbage).duty[fw::kLeft], 0);
  EXPECT_EQ(l.tick(at(3400, 1510, 1500)).duty[fw::kLeft], 0);  // inside the deadband
  EXPECT_GT(l.tick(at(3400, 1750, 1500)).duty[fw::kLeft], 0);
}

TEST(FirmwareLogic, OverCurrentStopsBothMotorsForTheHoldTime) {
  fw::RobotLogic l;
  auto step = [&](uint32_t t, float amps) {
    speeds(l, 0.5f, 0.5f, t);
    fw::Inputs in = at(t);
    in.current_amps[fw::kRight] = amps;
    return l.tick(in);
  };
  EXPECT_EQ(step(3000, 6.0f).duty[fw::kLeft], 255);   // a spike shorter than 50 ms is allowed
  EXPECT_EQ(step(3040, 6.0f).duty[fw::kLeft], 255);
  const fw::Outputs tripped = step(3050, 6.0f);
  EXPECT_EQ(tripped.duty[fw::kLeft], 0);
  EXPECT_STREQ(tripped.status, "failsafe: over-current");
  EXPECT_EQ(step(3100, 1.0f).duty[fw::kLeft], 0);     // held
  EXPECT_EQ(step(4049, 1.0f).duty[fw::kLeft], 0);
  EXPECT_EQ(step(4051, 1.0f).duty[fw::kLeft], 255);   // 1 s after the trip
}

TEST(FirmwareLogic, OverCurrentIsJudgedOnFilteredCurrentsNotSingleSamples) {
  fw::RobotLogic noisy, spike;
  auto step = [](fw::RobotLogic& l, uint32_t t, float amps) {
    speeds(l, 0.5f, 0.5f, t);
    fw::Inputs in = at(t);
    in.current_amps[fw::kLeft] = amps;
    return l.tick(in);
  };
  uint32_t tripped_at = 0;  // 8 A and 2 A samples in turn, 1 ms apart: 5 A on average, above the 4 A limit
  for (uint32_t t = 3000; t < 3300 && !tripped_at; ++t)
    if (step(noisy, t, t % 2 ? 8.0f : 2.0f).duty[fw::kLeft] == 0) tripped_at = t;
  EXPECT_GT(tripped_at, 3050u) << "tripped before over_current_ms";
  EXPECT_LT(tripped_at, 3150u) << "a noisy 5 A never tripped";
  step(spike, 2999, 1.0f);
  for (uint32_t t = 3000; t < 3300; ++t)  // one 12 A sample every 20 ms, 1 A between
    EXPECT_EQ(step(spike, t, t % 20 == 0 ? 12.0f : 1.0f).duty[fw::kLeft], 255) << "a single sample tripped at " << t;
}

TEST(FirmwareLogic, ParametersAreClampedToTheSensorsRange) {
  fw::RobotLogic l;
  EXPECT_TRUE(l.setParameter("over_current_amps", 20.0f));
  EXPECT_FLOAT_EQ(l.settings().over_current_amps, fw::kSensorRangeAmps);  // the ACS712-05B reads +-5 A
  EXPECT_TRUE(l.setParameter("speed_timeout_ms", 10.0f));
  EXPECT_EQ(l.settings().speed_timeout_ms, 50u);
  EXPECT_FALSE(l.setParameter("no_such_parameter", 1.0f));
}

TEST(FirmwareLogic, AnRcEdgeStampedAfterTheClockWasReadStillCounts) {
  fw::RobotLogic l;
  l.onMode(fw::kModeManual);
  fw::Inputs in = at(3000, 1750, 1500);
  in.rc_at_ms[0] = in.rc_at_ms[1] = 3001;  // the edge came between reading now and the timestamps
  const fw::Outputs o = l.tick(in);
  EXPECT_GT(o.duty[fw::kLeft], 0) << o.status;
}

TEST(FirmwareLogic, LedsShowTheStateUntilTheLinkSetsThem) {
  fw::RobotLogic l;
  speeds(l, 0.1f, 0.1f, 3000);
  fw::Outputs o = l.tick(at(3010));
  EXPECT_EQ(o.led[1], 255);  // green: driving
  l.onLed(0, 10), l.onLed(2, 30);
  o = l.tick(at(3020));
  EXPECT_EQ(o.led[0], 10);
  EXPECT_EQ(o.led[1], 0);
  EXPECT_EQ(o.led[2], 30);
}

// ---- the firmware's rosserial end ----------------------------------------------------------------------

namespace {

struct Host : fw::Link {  // collects what the robot sends, frame by frame
  void write(const uint8_t* data, uint16_t n) override { frames.feed(data, n); }
  size_t count(uint16_t topic) const { return frames.count(topic); }
  fm_test::FrameCollector frames;
};

void send(fw::SerialNode& node, uint16_t topic, const std::vector<uint8_t>& payload, uint32_t t) {
  for (uint8_t b : fm_test::frame(topic, payload)) node.onByte(b, t);
  node.onQuiet();
}

using fm_test::f32;

}  // namespace

TEST(FirmwareSerial, ATopicRequestIsAnsweredWithEveryTopicAndATimeRequest) {
  fw::RobotLogic logic;
  Host host;
  fw::SerialNode node(logic, host);
  send(node, RSW_ID_PUBLISHER, {}, 100);
  EXPECT_EQ(host.count(RSW_ID_PUBLISHER), 7u);
  EXPECT_EQ(host.count(RSW_ID_SUBSCRIBER), 8u);
  EXPECT_EQ(host.count(RSW_ID_TIME), 1u);
  // the first subscriber's TopicInfo, field by field
  for (const auto& f : host.frames.got)
    if (f.topic == RSW_ID_SUBSCRIBER) {
      rsw_reader r = rsw_reader_on(f.payload.data(), static_cast<uint16_t>(f.payload.size()));
      char name[64], type[64], md5[40];
      EXPECT_EQ(rsw_get_u16(&r), fw::kLeftSpeed);
      rsw_get_string(&r, name, 64), rsw_get_string(&r, type, 64), rsw_get_string(&r, md5, 40);
      EXPECT_EQ(rsw_get_i32(&r), fw::kRxBytes - RSW_OVERHEAD);  // buffer_size: the largest payload, not frame
      EXPECT_TRUE(rsw_read_whole(&r));
      EXPECT_STREQ(name, "robot/motor/left/speed");
      EXPECT_STREQ(type, "std_msgs/Float32");
      EXPECT_STREQ(md5, RSW_MD5_FLOAT32);
      break;
    }
}

TEST(FirmwareSerial, SpeedFramesDriveTheMotorsAndNothingIsPublishedBeforeTheTimeSync) {
  fw::RobotLogic logic;
  Host host;
  fw::SerialNode node(logic, host);
  fw::Inputs in;
  in.now_ms = 3000;
  node.publish(in, logic.tick(in), 3000);
  EXPECT_EQ(host.count(fw::kCurrentLeft), 0u);  // not synced: only the time request
  send(node, RSW_ID_TIME, std::vector<uint8_t>(8, 0), 3001);
  EXPECT_TRUE(node.linkUp(3001));
  send(node, fw::kLeftSpeed, f32(0.25f), 3002), send(node, fw::kRightSpeed, f32(-0.25f), 3002);
  send(node, fw::kLeftSpeed, {1, 2, 3}, 3003);  // a payload of the wrong size is ignored
  in.now_ms = 3010;
  const fw::Outputs out = logic.tick(in);
  EXPECT_EQ(out.duty[fw::kLeft], 127);
  EXPECT_EQ(out.duty[fw::kRight], -127);
  for (uint32_t t = 3010; t <= 4010; t += 10) in.now_ms = t, node.publish(in, logic.tick(in), t);
  EXPECT_GE(host.count(fw::kCurrentLeft), 20u);  // 20 Hz over 1 s
  EXPECT_LE(host.count(fw::kCurrentLeft), 21u);
  EXPECT_GE(host.count(fw::kRcTopic), 10u);
  EXPECT_GE(host.count(fw::kStatus), 2u);  // "ok", then the fail-safe when the speeds went stale
  send(node, RSW_ID_TX_STOP, {}, 4020);
  EXPECT_FALSE(node.linkUp(4020));
}
