// The depth-only recogniser: camera/depth/points -> objects_in (map frame) and markers; record UX services.
#include <ros/ros.h>

#include <cstdio>

#include "fleet_mapping/ros/recogniser_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "recogniser");
  try {
    fleet_mapping::RecogniserNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("recogniser: %s", e.what());
    std::fprintf(stderr, "recogniser: %s\n", e.what());
    return 1;
  }
  return 0;
}
