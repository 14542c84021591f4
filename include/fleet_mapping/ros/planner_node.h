#pragma once
// ROS face of the planner: a goal (goal_pose, any frame) and the map in; goal_path (nav_msgs/Path, map
// frame) and a status line out. Plans from the robot's pose in TF; plans again when a new map blocks
// the path. Every failure publishes an empty path with the reason, never a stale path.
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <optional>
#include <string>

#include "fleet_mapping/planning/ompl_planner.h"
#include "fleet_mapping/planning/wavefront_planner.h"

namespace fleet_mapping {

class PlannerNode {
 public:
  PlannerNode(ros::NodeHandle nh, ros::NodeHandle pnh);  // throws SettingsError on bad params

 private:
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onGoal(const geometry_msgs::PoseStamped::ConstPtr& msg);
  void replan(const std::string& why);
  void publish(const planning::Plan& plan, const std::string& status);
  bool robotPosition(Eigen::Vector2d& at);
  double radiusFromUrdf(double fallback, const std::string& which) const;

  ros::NodeHandle nh_, pnh_;
  planning::PlannerSettings settings_;
  std::unique_ptr<planning::WavefrontPlanner> wavefront_;
  std::unique_ptr<planning::OmplPlanner> ompl_;
  OccupancyGridData map_;
  bool have_map_ = false, replan_check_ = true;
  std::optional<Eigen::Vector2d> goal_;  // map frame
  std::vector<Eigen::Vector2d> path_;
  std::string map_frame_, base_frame_;
  double tf_timeout_ = 0.2;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Subscriber map_sub_, goal_sub_;
  ros::Publisher path_pub_, status_pub_;
  ros::Timer replan_timer_;  // replans from where the robot is: obstacles mapped late, drift
};

}  // namespace fleet_mapping
