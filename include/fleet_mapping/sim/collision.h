#pragma once
// Does a robot footprint at a pose touch anything it cannot pass under? (2D, world frame, metres)
#include <Eigen/Core>
#include <vector>

#include "fleet_mapping/common/pose2d.h"
#include "fleet_mapping/sim/world.h"

namespace fleet_mapping {
namespace sim {

// Samples the footprint outline every spacing metres; prisms entirely above robot_height are passable.
bool footprintCollides(const World& world, const std::vector<Prism>& extra,
                       const std::vector<Eigen::Vector2d>& footprint, const Pose2D& pose, double robot_height,
                       double spacing = 0.02);

// A convex footprint (either winding) with every edge moved out by d metres (square corners).
std::vector<Eigen::Vector2d> grownFootprint(const std::vector<Eigen::Vector2d>& footprint, double d);

// Free space around the footprint at a pose: the largest growth (to within `tolerance`, at most
// max_distance) that still touches nothing; 0 when it already collides. Square corners make it err low.
double footprintClearance(const World& world, const std::vector<Eigen::Vector2d>& footprint, const Pose2D& pose,
                          double robot_height, double max_distance = 0.5, double tolerance = 0.005);

}  // namespace sim
}  // namespace fleet_mapping
