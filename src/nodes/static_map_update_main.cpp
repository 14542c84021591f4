// The static map with the infrastructure cameras' obstacle moves applied: map_file or map_in -> map.
#include "fleet_mapping/ros/run_node.h"
#include "fleet_mapping/ros/static_map_update_node.h"

int main(int argc, char** argv) {
  return fleet_mapping::ros_conv::runNode<fleet_mapping::StaticMapUpdateNode>(argc, argv, "static_map_update");
}
