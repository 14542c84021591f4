#pragma once
// rviz markers of an exploration cycle: frontiers (spheres, larger for more gain), each robot's goal (an arrow
// from its approach point to its frontier) and the RRT trees (line lists).
#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>

#include "fleet_mapping/exploration/explorer.h"

namespace fleet_mapping {
namespace ros_conv {

visualization_msgs::MarkerArray explorationMarkers(const exploration::Explorer& e, const std::string& frame,
                                                   const ros::Time& stamp);

}  // namespace ros_conv
}  // namespace fleet_mapping
