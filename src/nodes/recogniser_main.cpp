// The depth-only recogniser: camera/depth/points -> objects_in (map frame) and markers; record UX services.
#include "fleet_mapping/ros/recogniser_node.h"
#include "fleet_mapping/ros/run_node.h"

int main(int argc, char** argv) {
  return fleet_mapping::ros_conv::runNode<fleet_mapping::RecogniserNode>(argc, argv, "recogniser");
}
