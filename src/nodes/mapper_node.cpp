// The RGB-D band mapper: point clouds + TF odometry -> a 1 cm occupancy grid and map -> odom.
#include <ros/ros.h>

#include <cstdio>

#include "fleet_mapping/ros/mapper_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "mapper");
  try {
    fleet_mapping::MapperNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("mapper: %s", e.what());
    std::fprintf(stderr, "mapper: %s\n", e.what());
    return 1;
  }
  return 0;
}
