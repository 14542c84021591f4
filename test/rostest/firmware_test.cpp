// Drives the firmware in simavr through the serial bridge, with line faults.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <std_msgs/Float32.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_srvs/Trigger.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "rostest_helpers.h"

namespace {

struct Watch {
  explicit Watch(ros::NodeHandle& nh) {
    outputs = nh.subscribe<std_msgs::Float64MultiArray>("robot1/firmware_sim/outputs", 50, [this](const auto& m) {
      if (m->data.size() < 8) return;
      avr_s = m->data[0], duty_l = m->data[1], duty_r = m->data[2], last_host_s = m->data[6], ++samples;
      // the rig timed the stop itself (to 1 ms of AVR time): a late sample here does not move it
      if (watch_stop && stop_s < 0 && m->data[7] >= 0.0) stop_s = m->data[7], stop_last_host_s = last_host_s;
    });
    diag = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10, [this](const auto& m) {
      for (const auto& s : m->status) {
        if (s.name.find("serial link") != std::string::npos) {
          link = s.message;
          for (const auto& kv : s.values) values[kv.key] = std::atoll(kv.value.c_str());
        }
        if (s.name.find("firmware_monitor") != std::string::npos) {
          firmware = s.message;
          for (const auto& kv : s.values) firmware_values[kv.key] = kv.value;
        }
      }
    });
    truth = nh.subscribe<geometry_msgs::PoseStamped>("robot1/ground_truth/pose", 10, [this](const auto& m) { x = m->pose.position.x; });
    left = nh.advertise<std_msgs::Float32>("robot1/robot/motor/left/speed", 10);
    right = nh.advertise<std_msgs::Float32>("robot1/robot/motor/right/speed", 10);
  }
  void speeds(float v) {
    std_msgs::Float32 m;
    m.data = v;
    left.publish(m), right.publish(m);
  }
  // Sends v at 20 Hz for wall seconds; returns the share of output samples with both duties near want.
  double drive(float v, double seconds, double want) {
    size_t near = 0, all = 0;
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::ok() && ros::WallTime::now() < end) {
      speeds(v);
      fm_rostest::spinUntil([] { return false; }, 0.05);
      ++all, near += std::abs(duty_l - want) < 0.02 && std::abs(duty_r - want) < 0.02;
    }
    return all ? static_cast<double>(near) / all : 0.0;
  }
  ros::Subscriber outputs, diag, truth;
  ros::Publisher left, right;
  double avr_s = 0, duty_l = 0, duty_r = 0, x = 0, last_host_s = 0;
  bool watch_stop = false;  // then stop_s: the AVR time both motors came to rest
  double stop_s = -1, stop_last_host_s = 0;
  size_t samples = 0;
  std::string link, firmware;
  std::map<std::string, long long> values;
  std::map<std::string, std::string> firmware_values;
};

}  // namespace

TEST(Firmware, ItDrivesThroughTheBridgeAndSurvivesLineFaults) {
  ros::NodeHandle nh;
  Watch w(nh);
  ASSERT_TRUE(fm_rostest::spinUntil([&] { return w.link == "connected"; }, 30.0)) << "link: " << w.link;
  const double x0 = w.x;
  const double steady = w.drive(0.25f, 2.0, 0.498);  // 0.25 m/s of 0.5: half duty
  std::printf("speed 0.25 m/s: duty %.3f / %.3f, %.0f %% of samples at half duty after the first second; robot moved %.2f m\n",
              w.duty_l, w.duty_r, 100 * steady, w.x - x0);
  EXPECT_NEAR(w.duty_l, 0.498, 0.01);
  EXPECT_GT(steady, 0.6);
  EXPECT_GT(w.x - x0, 0.2) << "the simulated robot did not move";
  EXPECT_EQ(w.firmware.rfind("driving", 0), 0u) << "firmware diagnostics: '" << w.firmware << "'";
  EXPECT_FALSE(w.firmware_values["last reset"].empty()) << "no reset cause on /diagnostics";

  // corrupt bytes both ways for 2 s: the motors keep going, the bridge counts the errors and stays up
  const long long errors_before = w.values["checksum errors"];
  std_srvs::Trigger t;
  ASSERT_TRUE(ros::service::call("robot1/firmware_sim/corrupt", t)) << "no corrupt service";
  const double during = w.drive(0.25f, 2.0, 0.498);
  w.drive(0.25f, 1.5, 0.498);  // the diagnostics come at 1 Hz
  std::printf("one byte in 37 corrupted each way for 2 s: half duty in %.0f %% of samples; checksum errors %lld -> %lld, resyncs %lld\n",
              100 * during, errors_before, w.values["checksum errors"], w.values["resyncs"]);
  EXPECT_GT(during, 0.5);
  EXPECT_GT(w.values["checksum errors"], errors_before);
  EXPECT_EQ(w.link, "connected");

  // the pty vanishes for 1 s and comes back: the bridge reopens it and drives again
  const long long reconnects = w.values["reconnects"];
  ASSERT_TRUE(ros::service::call("robot1/firmware_sim/drop_link", t));
  const ros::WallTime dropped = ros::WallTime::now();
  EXPECT_TRUE(fm_rostest::spinUntil([&] { return w.link != "connected"; }, 5.0)) << "the bridge never noticed";
  EXPECT_TRUE(fm_rostest::spinUntil([&] { w.speeds(0.25f); return w.link == "connected" && w.values["reconnects"] > reconnects; }, 15.0));
  std::printf("pty dropped for 1 s: link back after %.2f s (wall), reconnects %lld\n", (ros::WallTime::now() - dropped).toSec(),
              w.values["reconnects"]);
  EXPECT_GT(w.drive(0.25f, 1.5, 0.498), 0.3);

  // the bridge stops while speeds are being sent: the motors stop within 250 ms (AVR time) of its last byte
  w.drive(0.25f, 0.5, 0.498);
  ASSERT_GT(w.duty_l, 0.4);
  w.watch_stop = true;  // every output sample is looked at in its callback, in order
  ASSERT_EQ(std::system("rosnode kill /robot1/serial_bridge > /dev/null 2>&1"), 0);
  fm_rostest::spinUntil([&] {
    w.speeds(0.25f);
    return w.stop_s >= 0;
  }, 5.0);
  const double stopped_at = w.stop_s, last = w.stop_last_host_s;
  ASSERT_GE(stopped_at, 0) << "the motors kept going";
  std::printf("bridge killed: its last byte at AVR time %.3f s, motors stopped %.0f ms later (simulated)\n", last, (stopped_at - last) * 1e3);
  EXPECT_LE(stopped_at - last, 0.25);
  EXPECT_GT(stopped_at - last, 0.0);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "firmware_test");
  return RUN_ALL_TESTS();
}
