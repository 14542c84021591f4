// Exploration: the merged /map (or one robot's) and the robots' poses in; each robot's goal_pose out.
#include "fleet_mapping/ros/exploration_node.h"
#include "fleet_mapping/ros/run_node.h"

int main(int argc, char** argv) {
  return fleet_mapping::ros_conv::runNode<fleet_mapping::ExplorationNode>(argc, argv, "exploration");
}
