#pragma once
// ROS face of the path follower: follows <ns>/goal_path with the robot's latest pose from TF, publishes
// left/right track speeds (robot/motor/{left,right}/speed, m/s; off with ~publish_tracks false, when
// cmd_vel_tracks_node makes them for the firmware) and cmd_vel at ~rate_hz; stops at the goal, on an empty
// path and when the pose is older than ~tf_max_age. With ~align_at_goal it turns at the goal to the path's
// last heading. Params: config/mission.yaml.
#include <nav_msgs/Path.h>
#include <ros/ros.h>

#include <memory>
#include <string>

#include "fleet_mapping/planning/path_follower.h"
#include "fleet_mapping/ros/tf_policy.h"

namespace fleet_mapping {

class MissionNode {
 public:
  MissionNode(ros::NodeHandle nh, ros::NodeHandle pnh);  // throws SettingsError on bad params
  void run();  // until shutdown, at ~rate_hz

 private:
  void onPath(const nav_msgs::Path::ConstPtr& m);
  planning::FollowCommand step();
  void send(const planning::FollowCommand& c);

  ros::NodeHandle nh_;
  std::unique_ptr<planning::PathFollower> follower_;
  std::string map_frame_, base_frame_, last_status_;
  double rate_ = 20.0;
  bool align_at_goal_ = false, publish_tracks_ = true, have_path_ = false;
  ros_conv::NodeTf tf_;  // the robot's latest pose
  ros::Publisher left_pub_, right_pub_, twist_pub_, status_pub_;
  ros::Subscriber path_sub_;
};

}  // namespace fleet_mapping
