// The path planner: goal_pose + map + TF -> goal_path.
#include "fleet_mapping/ros/planner_node.h"
#include "fleet_mapping/ros/run_node.h"

int main(int argc, char** argv) {
  return fleet_mapping::ros_conv::runNode<fleet_mapping::PlannerNode>(argc, argv, "planner");
}
