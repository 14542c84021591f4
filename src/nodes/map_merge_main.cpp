// The map merger: every /<robot>/map -> the merged /map and TF map -> <robot>/map.
#include "fleet_mapping/ros/merge_node.h"
#include "fleet_mapping/ros/run_node.h"

int main(int argc, char** argv) {
  return fleet_mapping::ros_conv::runNode<fleet_mapping::MergeNode>(argc, argv, "map_merge");
}
