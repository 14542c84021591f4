#pragma once
// How far a robot must drive to each cell: Dijkstra from the robot over the cells it can stand on (free, and at
// least robot_radius from every obstacle), 8-connected (diagonals cost sqrt 2, never between two blocked sides).
// Unknown cells are not driven through. The assigner's path cost, not the straight-line distance.
#include <limits>
#include <vector>

#include "fleet_mapping/common/occupancy_grid.h"

namespace fleet_mapping {
namespace exploration {

class TravelDistance {
 public:
  static constexpr double kUnreachable = std::numeric_limits<double>::infinity();
  // standable: cells a robot's centre may be on (see standableCells).
  TravelDistance(const OccupancyGridData& g, const std::vector<uint8_t>& standable, const Eigen::Vector2d& from);
  double to(const Eigen::Vector2d& p) const;  // metres, kUnreachable when it cannot get there

 private:
  GridGeometry geometry_;
  std::vector<float> metres_;
};

// Free cells farther than robot_radius from any occupied one (1), else 0. The robot's own cell is added by
// TravelDistance (a robot that stands too near a wall can still leave it).
std::vector<uint8_t> standableCells(const OccupancyGridData& g, double robot_radius);

}  // namespace exploration
}  // namespace fleet_mapping
