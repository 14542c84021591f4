#pragma once
// How far a robot must drive to each cell: Dijkstra from the robot over the cells it can stand on (not occupied,
// and more than robot_radius from every obstacle), 8-connected (diagonals cost sqrt 2, never between two blocked
// sides). Unknown cells count as passable, as the planner takes them. The assigner's path cost, not the
// straight-line distance.
#include <cmath>
#include <limits>
#include <vector>

#include "fleet_mapping/common/occupancy_grid.h"

namespace fleet_mapping {
namespace exploration {

class TravelDistance {
 public:
  static constexpr double kUnreachable = std::numeric_limits<double>::infinity();
  // standable: cells a robot's centre may be on (see standableCells); within escape_radius of from, any cell not
  // occupied is passable too (a robot that stands nearer a wall than its radius can still leave).
  TravelDistance(const OccupancyGridData& g, const std::vector<uint8_t>& standable, const Eigen::Vector2d& from,
                 double escape_radius = 0.6);
  double to(const Eigen::Vector2d& p) const;  // metres, kUnreachable when it cannot get there
  bool reaches(int x, int y) const { return std::isfinite(metres_[static_cast<size_t>(y) * geometry_.width + x]); }  // a cell of g

 private:
  GridGeometry geometry_;
  std::vector<float> metres_;
};

// Cells not occupied and farther than robot_radius from any occupied one (1), else 0.
std::vector<uint8_t> standableCells(const OccupancyGridData& g, double robot_radius);
// Known free cells farther than robot_radius from anything occupied or unknown: where a robot that drives only
// through what its camera has seen can stand.
std::vector<uint8_t> standableKnownCells(const OccupancyGridData& g, double robot_radius);
// Cells not unknown and farther than radius from every unknown one.
std::vector<uint8_t> clearOfUnknown(const OccupancyGridData& g, double radius);
// The standable cell nearest p within max_distance, with a clear line of sight to p over non-occupied cells
// (a robot there sees p), at least min_distance away if there is such a cell (a depth camera is blind up close);
// false when there is none.
// Cells within avoid_radius of a point of avoid are not taken (it was seen from there before).
bool approachPoint(const OccupancyGridData& g, const std::vector<uint8_t>& standable, const Eigen::Vector2d& p,
                   double max_distance, Eigen::Vector2d& out, double min_distance = 0.0,
                   const std::vector<Eigen::Vector2d>& avoid = {}, double avoid_radius = 0.0);
// A robot at `at` (a standable cell within max_distance of p, in sight of it) still sees p from there.
bool stillApproaches(const OccupancyGridData& g, const std::vector<uint8_t>& standable, const Eigen::Vector2d& at,
                     const Eigen::Vector2d& p, double max_distance);

}  // namespace exploration
}  // namespace fleet_mapping
