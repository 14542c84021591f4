// Odometry from the depth camera and the track commands: odom -> base_link for a robot without wheel encoders.
#include "fleet_mapping/ros/depth_odometry_node.h"
#include "fleet_mapping/ros/run_node.h"

int main(int argc, char** argv) {
  return fleet_mapping::ros_conv::runNode<fleet_mapping::DepthOdometryNode>(argc, argv, "depth_odometry");
}
