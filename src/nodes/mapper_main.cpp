// The RGB-D band mapper: point clouds + TF odometry -> a 1 cm occupancy grid and map -> odom.
#include "fleet_mapping/ros/mapper_node.h"
#include "fleet_mapping/ros/run_node.h"

int main(int argc, char** argv) {
  return fleet_mapping::ros_conv::runNode<fleet_mapping::MapperNode>(argc, argv, "mapper");
}
