// The robot's microcontroller, simulated: the real firmware ELF in simavr (AvrRig) with its UART on a pty
// (~pty, for serial_bridge_node), driving the simulated tracked base: its motor PWM, read back, becomes
// <ns>/hardware/motor/{left,right}/speed (duty x ~max_track_speed) for sim_node (motor_topic: hardware/motor).
// Motor currents follow the duty (~amps_at_full_duty); ~rc_pulses (6 widths, us; 0 = none) feed the receiver.
// Line faults for tests: ~corrupt_every (a bit flipped in every n-th byte each way), the service ~corrupt
// (every ~corrupt_burst_every-th byte for ~corrupt_seconds) and the service ~drop_link (the pty vanishes for
// ~drop_seconds, then comes back under the same name).
#include <ros/ros.h>
#include <std_msgs/Float32.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_srvs/Trigger.h>

#include <cmath>
#include <fstream>

#include "fleet_mapping/firmware_sim/avr_rig.h"

namespace fsim = fleet_mapping::firmware_sim;

int main(int argc, char** argv) {
  ros::init(argc, argv, "firmware_sim");
  ros::NodeHandle nh, pnh("~");
  fsim::AvrRigSettings s;
  // default: the one this build made, or where `catkin_make install` put it when the build tree is gone
  const bool built = std::ifstream(FM_FIRMWARE_ELF).good();
  s.elf = pnh.param<std::string>("elf", built ? FM_FIRMWARE_ELF : FM_FIRMWARE_INSTALLED_ELF);
  s.pty_link = pnh.param<std::string>("pty", "/tmp/fleet_mapping_robot_tty");
  s.real_time_factor = pnh.param("real_time_factor", 1.0);
  const double max_speed = pnh.param("max_track_speed", 0.5), full_amps = pnh.param("amps_at_full_duty", 1.5);
  std::unique_ptr<fsim::AvrRig> rig;
  try {
    rig.reset(new fsim::AvrRig(s));
  } catch (const std::exception& e) {
    ROS_FATAL("firmware_sim: %s", e.what());
    return 1;
  }
  std::vector<int> rc;
  if (pnh.getParam("rc_pulses", rc))
    for (size_t ch = 0; ch < rc.size() && ch < 6; ++ch) rig->setRcPulse(static_cast<int>(ch), static_cast<uint16_t>(rc[ch]));
  rig->corruptEvery(static_cast<unsigned>(pnh.param("corrupt_every", 0)));
  rig->start();
  ROS_INFO("firmware_sim: %s on %s -> %s", s.elf.c_str(), s.pty_link.c_str(), rig->ptyName().c_str());
  ros::Publisher left = nh.advertise<std_msgs::Float32>("hardware/motor/left/speed", 10);
  ros::Publisher right = nh.advertise<std_msgs::Float32>("hardware/motor/right/speed", 10);
  // [avr s, duty l, duty r, led r, g, b, avr s of the last byte from the host, avr s both motors came to rest or -1]
  ros::Publisher outputs = pnh.advertise<std_msgs::Float64MultiArray>("outputs", 10);
  const double drop_seconds = pnh.param("drop_seconds", 1.0);
  ros::WallTimer restore;
  const double corrupt_seconds = pnh.param("corrupt_seconds", 2.0);
  const int burst_every = pnh.param("corrupt_burst_every", 37), steady_every = pnh.param("corrupt_every", 0);
  ros::WallTimer clean;
  ros::ServiceServer corrupt = pnh.advertiseService<std_srvs::Trigger::Request, std_srvs::Trigger::Response>(
      "corrupt", [&](auto&, auto& res) {
        rig->corruptEvery(static_cast<unsigned>(burst_every));
        clean = nh.createWallTimer(ros::WallDuration(corrupt_seconds), [&](const ros::WallTimerEvent&) {
          rig->corruptEvery(static_cast<unsigned>(steady_every));
        }, true);
        res.success = true, res.message = "one byte in " + std::to_string(burst_every) + " corrupted each way for " +
                                          std::to_string(corrupt_seconds) + " s";
        return true;
      });
  ros::ServiceServer drop = pnh.advertiseService<std_srvs::Trigger::Request, std_srvs::Trigger::Response>(
      "drop_link", [&](auto&, auto& res) {
        rig->dropPty();
        restore = nh.createWallTimer(ros::WallDuration(drop_seconds), [&](const ros::WallTimerEvent&) { rig->restorePty(); }, true);
        res.success = true, res.message = "the pty is gone for " + std::to_string(drop_seconds) + " s";
        return true;
      });
  ros::WallTimer tick = nh.createWallTimer(ros::WallDuration(0.01), [&](const ros::WallTimerEvent&) {
    const fsim::RigOutputs o = rig->outputs();
    for (int side = 0; side < 2; ++side) rig->setCurrent(side, std::abs(o.duty[side]) * full_amps);
    std_msgs::Float32 l, r;
    l.data = static_cast<float>(o.duty[0] * max_speed), r.data = static_cast<float>(o.duty[1] * max_speed);
    left.publish(l), right.publish(r);
    std_msgs::Float64MultiArray a;
    a.data = {rig->simulatedSeconds(), o.duty[0], o.duty[1], double(o.led[0]), double(o.led[1]), double(o.led[2]),
              rig->counters().last_to_avr_s, o.stopped_since_s};
    outputs.publish(a);
  });
  ros::spin();
  return 0;
}
