// The mission: goal_path + TF -> track speeds and cmd_vel (fleet_mapping/ros/mission_node.h).
#include "fleet_mapping/ros/mission_node.h"
#include "fleet_mapping/ros/run_node.h"

int main(int argc, char** argv) {
  return fleet_mapping::ros_conv::runNode<fleet_mapping::MissionNode>(argc, argv, "mission",
                                                                      [](fleet_mapping::MissionNode& n) { n.run(); });
}
