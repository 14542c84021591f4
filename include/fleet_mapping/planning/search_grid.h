#pragma once
// The planner's view of a costmap: per cell the surcharge a step onto it costs (0..maxCellCost), or
// kBlocked where the robot would touch an obstacle (inscribed and lethal costs) or may not go (unknown, when
// not traversable). A one-cell kBlocked border lets searches skip bounds checks. Built whole, then kept
// current box by box as the costmap changes.
#include <cstdint>
#include <utility>
#include <vector>

#include "fleet_mapping/costmap/costmap.h"
#include "fleet_mapping/planning/planner_settings.h"

namespace fleet_mapping {
namespace planning {

class SearchGrid {
 public:
  static constexpr uint8_t kBlocked = 255;

  void rebuild(const costmap::Costmap& c, const PlannerSettings& s);
  // Only the cells of box changed in c (same geometry as at rebuild).
  void update(const costmap::Costmap& c, const PlannerSettings& s, const costmap::CellBox& box);

  const GridGeometry& geometry() const { return g_; }
  int width() const { return g_.width; }
  int height() const { return g_.height; }
  int stride() const { return g_.width + 2; }
  bool contains(int gx, int gy) const { return g_.inside(gx, gy); }
  int index(int gx, int gy) const { return (gy + 1) * stride() + gx + 1; }
  int gridX(int index) const { return index % stride() - 1; }
  int gridY(int index) const { return index / stride() - 1; }
  uint8_t cost(int gx, int gy) const { return cost_[index(gx, gy)]; }
  const std::vector<uint8_t>& costs() const { return cost_; }  // padded, stride() per row
  static bool blocked(uint8_t c) { return c == kBlocked; }

  // Lets a robot standing where the costmap says inscribed leave without getting closer to any obstacle:
  // those cells reachable from (gx, gy) by steps that each move strictly away from the nearest lethal cell
  // become passable at surcharge. Returns what it changed, for restore().
  std::vector<std::pair<int, uint8_t>> openEscape(const costmap::Costmap& c, const PlannerSettings& s, int gx, int gy,
                                                  uint8_t surcharge);
  void restore(const std::vector<std::pair<int, uint8_t>>& changed);

 private:
  GridGeometry g_;
  std::vector<uint8_t> cost_;
};

}  // namespace planning
}  // namespace fleet_mapping
