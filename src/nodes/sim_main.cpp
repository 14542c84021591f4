// The simulator: a world file, robots on tracked bases, depth cameras, odometry and /clock.
#include "fleet_mapping/ros/sim_node.h"
#include "fleet_mapping/ros/run_node.h"

int main(int argc, char** argv) {
  return fleet_mapping::ros_conv::runNode<fleet_mapping::SimNode>(argc, argv, "sim",
                                                                [](fleet_mapping::SimNode& n) { n.run(); });
}
