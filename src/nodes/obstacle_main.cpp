// The infrastructure cameras' obstacles: detections from every fixed camera -> boxes on the map -> `obstacles`.
#include "fleet_mapping/ros/obstacle_node.h"
#include "fleet_mapping/ros/run_node.h"

int main(int argc, char** argv) {
  return fleet_mapping::ros_conv::runNode<fleet_mapping::ObstacleNode>(argc, argv, "obstacles");
}
