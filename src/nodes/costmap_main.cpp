// The layered costmap of one robot: pluginlib layers from ~plugins -> <ns>/costmap and <ns>/costmap_updates.
#include "fleet_mapping/ros/costmap_node.h"
#include "fleet_mapping/ros/run_node.h"

int main(int argc, char** argv) {
  return fleet_mapping::ros_conv::runNode<fleet_mapping::CostmapNode>(argc, argv, "costmap");
}
