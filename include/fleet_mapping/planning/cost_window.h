#pragma once
// The part of the map a plan is searched in, with the robot's size baked in: cells nearer an obstacle than
// the robot's radius are blocked, and a surcharge falling to zero over `clearance` keeps paths off walls.
// Only the window is inflated, so a short plan on a big map costs little.
#include <cstdint>
#include <vector>

#include "fleet_mapping/common/occupancy_grid.h"
#include "fleet_mapping/planning/planner_settings.h"

namespace fleet_mapping {
namespace planning {

class CostWindow {
 public:
  static constexpr uint8_t kOccupied = 255;  // an obstacle cell
  static constexpr uint8_t kInflated = 254;  // free, but the robot would touch an obstacle

  // Window [x0, x1) x [y0, y1) of grid cells (clipped to the grid).
  CostWindow(const OccupancyGridData& grid, int x0, int y0, int x1, int y1, const PlannerSettings& s);

  int x0() const { return x0_; }
  int y0() const { return y0_; }
  int width() const { return w_; }
  int height() const { return h_; }
  // Costs are stored with a one-cell border of kOccupied, so searches need no bounds checks.
  int stride() const { return w_ + 2; }
  bool contains(int gx, int gy) const { return gx >= x0_ && gy >= y0_ && gx < x0_ + w_ && gy < y0_ + h_; }
  int index(int gx, int gy) const { return (gy - y0_ + 1) * stride() + (gx - x0_ + 1); }
  int gridX(int index) const { return index % stride() - 1 + x0_; }
  int gridY(int index) const { return index / stride() - 1 + y0_; }
  uint8_t cost(int gx, int gy) const { return cost_[index(gx, gy)]; }
  const std::vector<uint8_t>& costs() const { return cost_; }  // padded, stride() per row
  static bool blocked(uint8_t c) { return c >= kInflated; }

  // Lets a robot standing in the inflated zone leave it without getting closer to any obstacle: inflated
  // cells reachable from the start by steps that each move strictly away from the nearest obstacle become
  // passable at the given surcharge. The grid and settings must be the ones the window was made from.
  void allowEscapeFrom(const OccupancyGridData& grid, const PlannerSettings& s, int gx, int gy, uint8_t surcharge);

 private:
  int x0_, y0_, w_, h_;
  std::vector<uint8_t> cost_;
};

}  // namespace planning
}  // namespace fleet_mapping
