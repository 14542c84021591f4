// Drives the firmware in simavr through the serial bridge, with line faults: the mission first (cmd_vel ->
// cmd_vel_tracks -> bridge -> firmware PWM -> simulated tracks), then speeds sent by this test.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <gtest/gtest.h>
#include <std_msgs/Float32.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_msgs/String.h>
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
      // the rig timed the stop itself (to 1 ms of AVR time): a late sample here does not move it; a stop the motors
      // came out of again (a fail-safe stop while the bridge still sends, on a loaded machine) is forgotten
      if (watch_stop && m->data[7] < 0.0) stop_s = -1;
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
    truth = nh.subscribe<geometry_msgs::PoseStamped>("robot1/ground_truth/pose", 10, [this](const auto& m) {
      x = m->pose.position.x, y = m->pose.position.y;
    });
    odom = nh.subscribe<nav_msgs::Odometry>("robot1/odom", 10, [this](const auto& m) {
      odom_x = m->pose.pose.position.x, odom_y = m->pose.pose.position.y;
    });
    mission = nh.subscribe<std_msgs::String>("robot1/mission_status", 10, [this](const auto& m) { mission_status = m->data; });
    path = nh.advertise<nav_msgs::Path>("robot1/goal_path", 1, true);
    left = nh.advertise<std_msgs::Float32>("robot1/robot/motor/left/speed", 10);
    right = nh.advertise<std_msgs::Float32>("robot1/robot/motor/right/speed", 10);
  }
  void speeds(float l, float r) {
    std_msgs::Float32 m;
    m.data = l, left.publish(m);
    m.data = r, right.publish(m);
  }
  // Sends track speeds (l, r = -l unless given) at 20 Hz for wall seconds; returns the share of output samples
  // with both duties near theirs (want for the left, -want or want for the right).
  double drive(float l, double seconds, double want, bool straight = false) {
    const float r = straight ? l : -l;
    const double want_r = straight ? want : -want;
    size_t near = 0, all = 0;
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::ok() && ros::WallTime::now() < end) {
      speeds(l, r);
      fm_rostest::spinUntil([] { return false; }, 0.05);
      ++all, near += std::abs(duty_l - want) < 0.02 && std::abs(duty_r - want_r) < 0.02;
    }
    return all ? static_cast<double>(near) / all : 0.0;
  }
  // A straight path from the robot (odom frame, where the mission drives in this test) to (gx, gy).
  void goTo(double gx, double gy) {
    nav_msgs::Path p;
    p.header.frame_id = "robot1/odom", p.header.stamp = ros::Time::now();
    for (int k = 0; k <= 20; ++k) {
      geometry_msgs::PoseStamped q;
      q.header = p.header;
      q.pose.position.x = odom_x + (gx - odom_x) * k / 20.0, q.pose.position.y = odom_y + (gy - odom_y) * k / 20.0;
      q.pose.orientation.w = 1.0;
      p.poses.push_back(q);
    }
    mission_status.clear();
    path.publish(p);
  }
  ros::Subscriber outputs, diag, truth, odom, mission;
  ros::Publisher left, right, path;
  std::string mission_status;
  double odom_x = NAN, odom_y = NAN;
  double avr_s = 0, duty_l = 0, duty_r = 0, x = 0, y = 0, last_host_s = 0;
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
  ASSERT_TRUE(fm_rostest::spinUntil([&] { return w.link == "connected" && std::isfinite(w.odom_x); }, 30.0)) << "link: " << w.link;

  // the mission drives to a goal 1.2 m to the robot's left: it turns, drives, stops there (by cmd_vel only)
  const double gx = w.odom_x, gy = w.odom_y + 1.2;
  w.goTo(gx, gy);
  EXPECT_TRUE(fm_rostest::spinUntil([&] { return w.mission_status == "at the goal"; }, 40.0)) << "mission: " << w.mission_status;
  const double miss = std::hypot(w.odom_x - gx, w.odom_y - gy);
  std::printf("mission through the firmware: '%s', %.3f m from the goal (odom)\n", w.mission_status.c_str(), miss);
  EXPECT_LT(miss, 0.1);
  const double x0 = w.x, y0 = w.y;
  const double steady = w.drive(0.25f, 2.0, 0.498, true);  // 0.25 m/s of 0.5: half duty
  std::printf("speed 0.25 m/s: duty %.3f / %.3f, %.0f %% of samples at half duty after the first second; robot moved %.2f m\n",
              w.duty_l, w.duty_r, 100 * steady, std::hypot(w.x - x0, w.y - y0));
  EXPECT_NEAR(w.duty_l, 0.498, 0.01);
  EXPECT_GT(steady, 0.6);
  EXPECT_GT(std::hypot(w.x - x0, w.y - y0), 0.2) << "the simulated robot did not move";
  // from here on it turns on the spot (-0.25 / +0.25 m/s), staying clear of the walls for the mission's last goal
  EXPECT_EQ(w.firmware.rfind("driving", 0), 0u) << "firmware diagnostics: '" << w.firmware << "'";
  EXPECT_FALSE(w.firmware_values["last reset"].empty()) << "no reset cause on /diagnostics";

  // corrupt bytes both ways for 2 s: the motors keep going, the bridge counts the errors and stays up
  const long long errors_before = w.values["checksum errors"];
  std_srvs::Trigger t;
  ASSERT_TRUE(ros::service::call("robot1/firmware_sim/corrupt", t)) << "no corrupt service";
  const double during = w.drive(0.25f, 2.0, 0.498);
  w.drive(0.25f, 1.5, 0.498);  // the diagnostics come at 1 Hz
  std::printf("one byte in 37 corrupted each way for 2 s: half duty (turning) in %.0f %% of samples; checksum errors %lld -> %lld, resyncs %lld\n",
              100 * during, errors_before, w.values["checksum errors"], w.values["resyncs"]);
  EXPECT_GT(during, 0.5);
  EXPECT_GT(w.values["checksum errors"], errors_before);
  EXPECT_EQ(w.link, "connected");

  // the pty vanishes for 1 s and comes back: the bridge reopens it and drives again
  const long long reconnects = w.values["reconnects"];
  ASSERT_TRUE(ros::service::call("robot1/firmware_sim/drop_link", t));
  const ros::WallTime dropped = ros::WallTime::now();
  // noticed: seen down, or already reopened (a 1 Hz diagnostics message can miss a short outage)
  EXPECT_TRUE(fm_rostest::spinUntil([&] { return w.link != "connected" || w.values["reconnects"] > reconnects; }, 5.0))
      << "the bridge never noticed";
  EXPECT_TRUE(fm_rostest::spinUntil([&] { w.speeds(0.25f, -0.25f); return w.link == "connected" && w.values["reconnects"] > reconnects; }, 15.0));
  std::printf("pty dropped for 1 s: link back after %.2f s (wall), reconnects %lld\n", (ros::WallTime::now() - dropped).toSec(),
              w.values["reconnects"]);
  EXPECT_GT(w.drive(0.25f, 1.5, 0.498), 0.3);

  // the bridge stops while the mission drives: the motors stop within 250 ms (AVR time) of its last byte
  w.goTo(w.odom_x, 1.0);  // back south, clear of the crate
  ASSERT_TRUE(fm_rostest::spinUntil([&] { return w.mission_status == "following" && w.duty_l > 0.3 && w.duty_r > 0.3; }, 20.0))
      << "mission: " << w.mission_status << ", duty " << w.duty_l << " / " << w.duty_r;
  w.watch_stop = true;  // every output sample is looked at in its callback, in order
  ASSERT_EQ(std::system("rosnode kill /robot1/serial_bridge > /dev/null 2>&1"), 0);
  fm_rostest::spinUntil([&] { return w.stop_s >= 0; }, 5.0);
  fm_rostest::spinUntil([] { return false; }, 1.0);  // the stop that lasts: the motors stay still with no bridge
  const double stopped_at = w.stop_s, last = w.stop_last_host_s;
  ASSERT_GE(stopped_at, 0) << "the motors kept going";
  std::printf("bridge killed while the mission was '%s': its last byte at AVR time %.3f s, motors stopped %.0f ms later (simulated)\n", w.mission_status.c_str(), last, (stopped_at - last) * 1e3);
  EXPECT_LE(stopped_at - last, 0.25);
  EXPECT_GT(stopped_at - last, 0.0);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "firmware_test");
  return RUN_ALL_TESTS();
}
