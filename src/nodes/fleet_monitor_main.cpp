// The demo's run monitor: progress lines, the run's log under ~results_dir, and the end of the run.
#include "fleet_mapping/ros/fleet_monitor_node.h"
#include "fleet_mapping/ros/run_node.h"

int main(int argc, char** argv) {
  return fleet_mapping::ros_conv::runNode<fleet_mapping::FleetMonitorNode>(argc, argv, "fleet_monitor");
}
