#pragma once
// The map the explorer works on: the input coarsened to `resolution` (a cell is occupied if any of its fine cells
// is, else free if at least half of them are known free, else unknown), grown to hold every robot, with where the
// robots have stood marked free (a depth camera never sees the floor under and right before its robot, so a mapper's
// map may not even hold the cell a robot stands on).
#include <Eigen/Core>
#include <vector>

#include "fleet_mapping/common/occupancy_grid.h"

namespace fleet_mapping {
namespace exploration {

// Coarser by an integer factor (resolution / g.resolution, rounded; <= 1: g itself).
OccupancyGridData coarsened(const OccupancyGridData& g, double resolution);

class ExplorationMap {
 public:
  // footprint_radius 0: robots' places are not marked.
  ExplorationMap(double resolution, double footprint_radius, double trail_step = 0.1);
  const OccupancyGridData& update(const OccupancyGridData& g, const std::vector<Eigen::Vector2d>& robots);
  const OccupancyGridData& map() const { return map_; }

 private:
  void growToHold(const std::vector<Eigen::Vector2d>& points, double margin);
  void markTrail();

  double resolution_, radius_, step_;
  std::vector<Eigen::Vector2d> trail_;  // where robots stood, every trail_step
  OccupancyGridData map_;
};

}  // namespace exploration
}  // namespace fleet_mapping
