#include "fleet_mapping/ros/mission_node.h"

#include <geometry_msgs/Twist.h>
#include <std_msgs/Float32.h>
#include <std_msgs/String.h>

#include <optional>

#include "fleet_mapping/common/pose_lift.h"
#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/planning/planner_params.h"
#include "fleet_mapping/ros/conversions.h"
#include "fleet_mapping/ros/params.h"

namespace fleet_mapping {
namespace {

planning::FollowerSettings readSettings(const ros_conv::RosParamSource& p, const ros::NodeHandle& nh) {
  planning::FollowerSettings s = planning::readFollowerSettings(p);
  if (const auto model = ros_conv::robotModelOf(nh)) s.track_width = model->track_width;
  s.validate();
  return s;
}

}  // namespace

MissionNode::MissionNode(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh),
      tf_("mission", nh, pnh, {0.0, 0.5, 0.05, false}) {
  const ros_conv::RosParamSource params(pnh);
  follower_ = std::make_unique<planning::PathFollower>(readSettings(params, nh));
  const std::string prefix = ros_conv::tfPrefixForNamespace(nh.getNamespace());
  map_frame_ = prefix + "map", base_frame_ = prefix + "base_link";
  params.read("map_frame", map_frame_);
  params.read("base_frame", base_frame_);
  params.read("rate_hz", rate_);
  require(rate_ > 0.0, "~rate_hz", "must be > 0 Hz");
  params.read("align_at_goal", align_at_goal_);
  params.read("publish_tracks", publish_tracks_);
  left_pub_ = nh.advertise<std_msgs::Float32>("robot/motor/left/speed", 5);
  right_pub_ = nh.advertise<std_msgs::Float32>("robot/motor/right/speed", 5);
  twist_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 5);
  status_pub_ = nh.advertise<std_msgs::String>("mission_status", 1, true);
  path_sub_ = nh.subscribe("goal_path", 1, &MissionNode::onPath, this);
}

void MissionNode::run() {
  for (ros::Rate r(rate_); ros::ok(); r.sleep()) {
    ros::spinOnce();
    if (!have_path_) continue;
    const planning::FollowCommand c = step();
    send(c);
    if (c.done) have_path_ = false;  // stopped; a new path starts it again
  }
}

void MissionNode::onPath(const nav_msgs::Path::ConstPtr& m) {
  std::vector<Eigen::Vector2d> path;
  for (const auto& p : m->poses) path.emplace_back(p.pose.position.x, p.pose.position.y);
  std::optional<double> yaw;
  if (align_at_goal_ && !m->poses.empty()) yaw = ros_conv::toPose2D(m->poses.back().pose).yaw;
  follower_->setPath(path, yaw);
  have_path_ = follower_->active();
}

// One follower step at the robot's latest pose; stopped when there is no fresh one.
planning::FollowCommand MissionNode::step() {
  std::string why;
  ros::Time stamp;
  const auto pose = tf_.latest(map_frame_, base_frame_, why, &stamp);
  if (pose) return follower_->step(flattenPose(*pose), stamp.toSec());
  ROS_WARN_THROTTLE(5.0, "mission: stopped: no fresh pose (%s)", why.c_str());
  planning::FollowCommand stop;
  stop.status = "stopped: no fresh pose";  // one status for the whole outage, the reason in the log
  return stop;
}

void MissionNode::send(const planning::FollowCommand& c) {
  std_msgs::Float32 l, r;
  l.data = static_cast<float>(c.left), r.data = static_cast<float>(c.right);
  if (publish_tracks_) left_pub_.publish(l), right_pub_.publish(r);
  geometry_msgs::Twist t;
  t.linear.x = c.linear, t.angular.z = c.angular;
  twist_pub_.publish(t);
  if (c.status == last_status_) return;
  std_msgs::String s;
  s.data = last_status_ = c.status;
  status_pub_.publish(s);
  ROS_INFO("mission: %s", c.status.c_str());
}

}  // namespace fleet_mapping
