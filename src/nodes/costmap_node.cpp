// The layered costmap of one robot: pluginlib layers from ~plugins -> <ns>/costmap and <ns>/costmap_updates.
#include <ros/ros.h>

#include <cstdio>

#include "fleet_mapping/ros/costmap_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "costmap");
  try {
    fleet_mapping::CostmapNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("costmap: %s", e.what());
    std::fprintf(stderr, "costmap: %s\n", e.what());
    return 1;
  }
  return 0;
}
