#pragma once
// ROS face of the planner: a goal (goal_pose, any frame) and the map in; goal_path (nav_msgs/Path, map
// frame) and a status line out. With ~use_costmap it plans on <ns>/costmap + <ns>/costmap_updates (a
// costmap_node's, costmap_2d's values); without, on <ns>/map + <ns>/map_updates, inflated here by the same
// static and inflation layers. Plans from the robot's pose in TF; plans again when a change blocks the path.
// Every failure publishes an empty path with the reason, never a stale path. The path's last pose carries the
// goal's heading.
#include <geometry_msgs/PoseStamped.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>

#include <memory>
#include <optional>
#include <string>

#include "fleet_mapping/planning/ompl_planner.h"
#include "fleet_mapping/planning/wavefront_planner.h"
#include "fleet_mapping/ros/tf_policy.h"
#include "fleet_mapping/ros/stage_timings.h"

namespace fleet_mapping {

class PlannerNode {
 public:
  PlannerNode(ros::NodeHandle nh, ros::NodeHandle pnh);  // throws SettingsError on bad params

 private:
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onUpdate(const map_msgs::OccupancyGridUpdate::ConstPtr& msg);
  void mapChanged();
  void onGoal(const geometry_msgs::PoseStamped::ConstPtr& msg);
  void replan(const std::string& why);
  void publish(const planning::Plan& plan, const std::string& status);
  bool robotPosition(Eigen::Vector2d& at);
  double radiusFromUrdf(double fallback, const std::string& which) const;

  ros::NodeHandle nh_, pnh_;
  StageTimings timings_{pnh_};  // ~stage_timings
  planning::PlannerSettings settings_;
  std::unique_ptr<planning::WavefrontPlanner> wavefront_;  // keeps the map state for either backend
  std::unique_ptr<planning::OmplPlanner> ompl_;
  bool use_costmap_ = false, replan_check_ = true;
  std::optional<Eigen::Vector2d> goal_;  // map frame
  std::optional<double> goal_yaw_;       // the goal's heading, on the path's last pose (none: a zero quaternion)
  std::vector<Eigen::Vector2d> path_;
  std::string map_frame_, base_frame_;
  ros_conv::NodeTf tf_;  // goals, the robot's latest pose
  ros::Subscriber map_sub_, update_sub_, goal_sub_;
  ros::Publisher path_pub_, status_pub_;
  ros::Timer replan_timer_;  // replans from where the robot is: obstacles mapped late, drift
};

}  // namespace fleet_mapping
