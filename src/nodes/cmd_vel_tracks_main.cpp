// cmd_vel -> track speeds, for a robot whose firmware drives the tracks: geometry_msgs/Twist on <ns>/cmd_vel in,
// robot/motor/{left,right}/speed (std_msgs/Float32, m/s) out at ~rate_hz while the last twist is fresher than
// ~timeout, then zero once. The firmware stops tracks that are not refreshed (its speed timeout), so a dead
// teleop or planner stops the robot both here and there. Track width from the URDF; config/cmd_vel_tracks.yaml.
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <std_msgs/Float32.h>

#include <cstdio>
#include <memory>

#include "fleet_mapping/robot/track_command.h"
#include "fleet_mapping/ros/params.h"

namespace fm = fleet_mapping;

namespace {

fm::robot::CmdVelRelaySettings readSettings(const ros::NodeHandle& nh, const fm::ros_conv::RosParamSource& p) {
  fm::robot::CmdVelRelaySettings s;
  if (const auto model = fm::ros_conv::robotModelOf(nh)) s.track_width = model->track_width;
  else p.read("track_width", s.track_width);  // no robot_description: say it
  return fm::robot::readCmdVelRelaySettings(p, s);
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "cmd_vel_tracks");
  ros::NodeHandle nh, pnh("~");
  const fm::ros_conv::RosParamSource params(pnh);
  std::unique_ptr<fm::robot::CmdVelRelay> relay;
  double rate = 0.0;
  try {
    const fm::robot::CmdVelRelaySettings s = readSettings(nh, params);
    relay = std::make_unique<fm::robot::CmdVelRelay>(s);
    rate = s.rate_hz;
  } catch (const std::exception& e) {
    ROS_FATAL("cmd_vel_tracks: %s", e.what());
    std::fprintf(stderr, "cmd_vel_tracks: %s\n", e.what());
    return 1;
  }
  ros::Publisher left = nh.advertise<std_msgs::Float32>("robot/motor/left/speed", 5);
  ros::Publisher right = nh.advertise<std_msgs::Float32>("robot/motor/right/speed", 5);
  ros::Subscriber sub = nh.subscribe<geometry_msgs::Twist>("cmd_vel", 5, [&](const geometry_msgs::Twist::ConstPtr& m) {
    if (!relay->onTwist(m->linear.x, m->angular.z, ros::Time::now().toSec()))
      ROS_WARN_THROTTLE(1.0, "cmd_vel_tracks: ignoring a non-finite cmd_vel (the last good one stands until it times out)");
  });
  for (ros::Rate r(rate); ros::ok(); r.sleep()) {
    ros::spinOnce();
    const auto t = relay->tick(ros::Time::now().toSec());
    if (!t) continue;
    std_msgs::Float32 l, rt;
    l.data = static_cast<float>(t->left), rt.data = static_cast<float>(t->right);
    left.publish(l), right.publish(rt);
  }
  return 0;
}
