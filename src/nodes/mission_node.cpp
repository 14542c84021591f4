// The mission: follows <ns>/goal_path with the robot's pose from TF, publishes left/right track speeds
// (robot/motor/{left,right}/speed, m/s; off with ~publish_tracks false, when cmd_vel_tracks_node turns cmd_vel
// into them for the firmware) and cmd_vel; stops at the goal and when the path is empty or the
// pose goes stale. With ~align_at_goal it turns at the goal to the path's last heading (the goal pose's, from
// the planner). Params: config/mission.yaml.
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <std_msgs/Float32.h>
#include <std_msgs/String.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cstdio>
#include <optional>

#include "fleet_mapping/planning/path_follower.h"
#include "fleet_mapping/planning/planner_params.h"
#include "fleet_mapping/ros/conversions.h"
#include "fleet_mapping/ros/params.h"

namespace fm = fleet_mapping;

namespace {

fm::planning::FollowerSettings readSettings(const fm::ros_conv::RosParamSource& p, const ros::NodeHandle& nh) {
  fm::planning::FollowerSettings s = fm::planning::readFollowerSettings(p);
  if (const auto model = fm::ros_conv::robotModelOf(nh)) s.track_width = model->track_width;
  s.validate();
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "mission");
  ros::NodeHandle nh, pnh("~");
  const fm::ros_conv::RosParamSource params(pnh);
  std::unique_ptr<fm::planning::PathFollower> follower;
  std::string map_frame = fm::ros_conv::tfPrefixForNamespace(nh.getNamespace()) + "map";
  std::string base_frame = fm::ros_conv::tfPrefixForNamespace(nh.getNamespace()) + "base_link";
  double rate = 20.0, pose_timeout = 0.5;
  bool align_at_goal = false, publish_tracks = true;
  try {
    follower = std::make_unique<fm::planning::PathFollower>(readSettings(params, nh));
    params.read("map_frame", map_frame);
    params.read("base_frame", base_frame);
    params.read("rate_hz", rate);
    params.read("pose_timeout", pose_timeout);
    params.read("align_at_goal", align_at_goal);
    params.read("publish_tracks", publish_tracks);
  } catch (const std::exception& e) {
    ROS_FATAL("mission: %s", e.what());
    std::fprintf(stderr, "mission: %s\n", e.what());
    return 1;
  }
  tf2_ros::Buffer tf;
  tf2_ros::TransformListener listener(tf);
  ros::Publisher left = nh.advertise<std_msgs::Float32>("robot/motor/left/speed", 5);
  ros::Publisher right = nh.advertise<std_msgs::Float32>("robot/motor/right/speed", 5);
  ros::Publisher twist = nh.advertise<geometry_msgs::Twist>("cmd_vel", 5);
  ros::Publisher status = nh.advertise<std_msgs::String>("mission_status", 1, true);
  bool have_path = false;
  std::string last_status;
  ros::Subscriber sub = nh.subscribe<nav_msgs::Path>("goal_path", 1, [&](const nav_msgs::Path::ConstPtr& m) {
    std::vector<Eigen::Vector2d> path;
    for (const auto& p : m->poses) path.emplace_back(p.pose.position.x, p.pose.position.y);
    std::optional<double> yaw;
    if (align_at_goal && !m->poses.empty()) yaw = fm::ros_conv::toPose2D(m->poses.back().pose).yaw;
    follower->setPath(path, yaw);
    have_path = follower->active();
  });
  auto send = [&](const fm::planning::FollowCommand& c) {
    std_msgs::Float32 l, r;
    l.data = static_cast<float>(c.left), r.data = static_cast<float>(c.right);
    if (publish_tracks) left.publish(l), right.publish(r);
    geometry_msgs::Twist t;
    t.linear.x = c.linear, t.angular.z = c.angular;
    twist.publish(t);
    if (c.status != last_status) {
      std_msgs::String s;
      s.data = last_status = c.status;
      status.publish(s);
      ROS_INFO("mission: %s", c.status.c_str());
    }
  };
  for (ros::Rate r(rate); ros::ok(); r.sleep()) {
    ros::spinOnce();
    if (!have_path) continue;
    fm::planning::FollowCommand c;
    try {
      const auto t = tf.lookupTransform(map_frame, base_frame, ros::Time(0));
      if ((ros::Time::now() - t.header.stamp).toSec() > pose_timeout) throw tf2::TransformException("pose is stale");
      c = follower->step(fm::ros_conv::toPose2D(t.transform), t.header.stamp.toSec());
    } catch (const tf2::TransformException& e) {
      c = fm::planning::FollowCommand{};
      c.status = std::string("stopped: no fresh pose (") + e.what() + ")";
    }
    send(c);
    if (c.done) have_path = false;  // stopped; a new path starts it again
  }
  return 0;
}
