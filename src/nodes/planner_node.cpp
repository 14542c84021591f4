// The path planner: goal_pose + map + TF -> goal_path.
#include <ros/ros.h>

#include <cstdio>

#include "fleet_mapping/ros/planner_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "planner");
  try {
    fleet_mapping::PlannerNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("planner: %s", e.what());
    std::fprintf(stderr, "planner: %s\n", e.what());
    return 1;
  }
  return 0;
}
