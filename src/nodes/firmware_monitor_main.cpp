// The firmware's state on /diagnostics ("firmware" status: motor currents, mode, fail-safe status, last reset
// cause), from the topics the bridge publishes for it (robot/current/left|right, robot/mode/state, robot/status,
// robot/reset_cause, relative to the node's namespace). ~warn_amps, ~stale_s: see HealthSettings.
#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <std_msgs/Float32.h>
#include <std_msgs/String.h>
#include <std_msgs/UInt8.h>

#include <mutex>

#include "fleet_mapping/serial_bridge/firmware_health.h"

namespace sb = fleet_mapping::serial_bridge;

namespace {

class FirmwareMonitor {
 public:
  FirmwareMonitor(ros::NodeHandle nh, ros::NodeHandle pnh) {
    pnh.param("warn_amps", settings_.warn_amps, settings_.warn_amps);
    pnh.param("stale_s", settings_.stale_s, settings_.stale_s);
    settings_.validate();
    subs_.push_back(nh.subscribe<std_msgs::Float32>("robot/current/left", 5, [this](const std_msgs::Float32::ConstPtr& m) { update([&] { s_.current_left = m->data; }); }));
    subs_.push_back(nh.subscribe<std_msgs::Float32>("robot/current/right", 5, [this](const std_msgs::Float32::ConstPtr& m) { update([&] { s_.current_right = m->data; }); }));
    subs_.push_back(nh.subscribe<std_msgs::UInt8>("robot/mode/state", 5, [this](const std_msgs::UInt8::ConstPtr& m) { update([&] { s_.mode = m->data & 0x7F, s_.headless = m->data & 0x80; }); }));
    subs_.push_back(nh.subscribe<std_msgs::String>("robot/status", 5, [this](const std_msgs::String::ConstPtr& m) { update([&] { s_.status = m->data; }); }));
    subs_.push_back(nh.subscribe<std_msgs::String>("robot/reset_cause", 5, [this](const std_msgs::String::ConstPtr& m) { update([&] { s_.reset_cause = m->data; }); }));
    updater_.setHardwareID("firmware");
    updater_.add("firmware", this, &FirmwareMonitor::diagnose);
    timer_ = nh.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) { updater_.force_update(); });
  }

 private:
  template <class F>
  void update(F f) {
    std::lock_guard<std::mutex> lock(m_);
    f();
    s_.last_update_s = ros::WallTime::now().toSec();
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& d) {
    std::lock_guard<std::mutex> lock(m_);
    const sb::Health h = sb::summarise(s_, ros::WallTime::now().toSec(), settings_);
    d.summary(static_cast<unsigned char>(h.level), h.message);
    d.add("current left (A)", s_.current_left);
    d.add("current right (A)", s_.current_right);
    d.add("mode", sb::modeName(s_.mode) + (s_.headless ? ", headless" : ""));
    d.add("status", s_.status);
    d.add("last reset", s_.reset_cause);
  }

  sb::HealthSettings settings_;
  sb::FirmwareState s_;
  std::mutex m_;
  std::vector<ros::Subscriber> subs_;
  diagnostic_updater::Updater updater_;
  ros::WallTimer timer_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "firmware_monitor");
  try {
    FirmwareMonitor monitor{ros::NodeHandle(), ros::NodeHandle("~")};
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("firmware_monitor: %s", e.what());
    return 1;
  }
  return 0;
}
