// The simulator: a world file, robots on tracked bases, depth cameras, odometry and /clock.
#include <ros/ros.h>

#include <cstdio>

#include "fleet_mapping/ros/sim_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim");
  try {
    fleet_mapping::SimNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    node.run();
  } catch (const std::exception& e) {
    ROS_FATAL("sim: %s", e.what());
    std::fprintf(stderr, "sim: %s\n", e.what());
    return 1;
  }
  return 0;
}
