// The map merger: every /<robot>/map -> the merged /map and TF map -> <robot>/map.
#include <ros/ros.h>

#include <cstdio>

#include "fleet_mapping/ros/merge_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "map_merge");
  try {
    fleet_mapping::MergeNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("map_merge: %s", e.what());
    std::fprintf(stderr, "map_merge: %s\n", e.what());
    return 1;
  }
  return 0;
}
