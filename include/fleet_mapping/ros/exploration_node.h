#pragma once
// ROS face of the explorer: the exploration map (the merged /map, or one robot's map) and each robot's pose by TF
// in; every cycle (~rate_hz) each robot's new goal out on <robot>/goal_pose, in that robot's own map frame (through
// the merger's TF), facing its frontier. A goal ends when the robot's mission says "at the goal" (reached) or
// "stuck", or its planner refuses it (no path, goal in an obstacle): failed goals are blacklisted and the robot
// gets another frontier. A robot whose pose is older than ~tf_max_age (no TF, nodes killed) is skipped with a
// warning and its goal goes to the others. A robot the merger has not placed yet (no TF from the exploration map to
// its frame, a fresh pose in its own map frame) explores its own map (~robot_map_topic) alone until it is placed.
// ~status (ExplorationStatus) and ~markers (frontiers, goals, trees).
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fleet_mapping/ros/tf_policy.h"
#include "fleet_mapping/common/occupancy_grid.h"
#include "fleet_mapping/exploration/fleet_explorer.h"
#include "fleet_mapping/ros/stage_timings.h"

namespace fleet_mapping {

class ExplorationNode {
 public:
  ExplorationNode(ros::NodeHandle nh, ros::NodeHandle pnh);  // throws SettingsError on bad params

 private:
  struct Robot {
    std::string name, base_frame, goal_frame, own_map_topic;
    ros::Publisher goal_pub;
    ros::Subscriber planner_sub, mission_sub, own_map_sub;  // own_map_sub: only while not placed
    OccupancyGridData own_map;
    bool have_own_map = false;
    ros::Time goal_sent;
    std::string where = "placed";  // placed, alone or no pose: warned when it changes
  };
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onOwnMap(size_t robot, const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onPlanner(size_t robot, const std::string& status);
  void onMission(size_t robot, const std::string& status);
  void cycle();
  std::vector<exploration::FleetRobotInput> robotInputs();
  exploration::RobotInput poseIn(const std::string& frame, const Robot& r, std::string& why);
  void followOwnMap(size_t robot, bool needed);
  void report(Robot& r, const std::string& where, const std::string& why);
  void reportExplored();
  void sendGoal(size_t robot, const exploration::RobotGoal& goal);
  void publishStatus();
  double robotRadius(double fallback, const std::string& robot) const;

  ros::NodeHandle nh_, pnh_;
  StageTimings timings_{pnh_};  // ~stage_timings
  std::unique_ptr<exploration::FleetExplorer> explorer_;
  std::vector<Robot> robots_;
  OccupancyGridData map_;
  std::string map_frame_;
  bool have_map_ = false;
  ros_conv::NodeTf tf_;  // robots' latest poses (older than ~tf_max_age: skipped), goals
  ros::Subscriber map_sub_;
  ros::Publisher status_pub_, marker_pub_;
  ros::Timer timer_;
  bool explored_reported_ = false;
  std::string explored_map_;  // ~explored_map: where the map is saved when explored ("": not saved)
};

}  // namespace fleet_mapping
