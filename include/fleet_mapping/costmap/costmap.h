#pragma once
// The master grid of costs (costmap_2d's values, uint8 per cell) and the cell boxes layers update.
#include <cstdint>
#include <string>
#include <vector>

#include "fleet_mapping/common/grid_patch.h"
#include "fleet_mapping/common/occupancy_grid.h"
#include "fleet_mapping/costmap/cost_values.h"

namespace fleet_mapping {
namespace costmap {

using ::fleet_mapping::CellBox;
using ::fleet_mapping::GridPatch;

class Costmap {
 public:
  Costmap() = default;
  Costmap(const GridGeometry& g, uint8_t fill) { resize(g, fill); }

  void resize(const GridGeometry& g, uint8_t fill);  // every cell set to fill
  const GridGeometry& geometry() const { return g_; }
  int width() const { return g_.width; }
  int height() const { return g_.height; }
  double resolution() const { return g_.resolution; }
  CellBox all() const { return {0, 0, g_.width, g_.height}; }

  size_t index(int x, int y) const { return static_cast<size_t>(y) * g_.width + x; }
  uint8_t cost(int x, int y) const { return costs_[index(x, y)]; }
  void setCost(int x, int y, uint8_t c) { costs_[index(x, y)] = c; }
  const std::vector<uint8_t>& costs() const { return costs_; }
  std::vector<uint8_t>& costs() { return costs_; }
  void fill(const CellBox& box, uint8_t value);  // clipped to the grid
  // The cells that hold map-frame metres [min, max] (clipped; empty when it misses the grid).
  CellBox cellsCovering(const Eigen::Vector2d& min, const Eigen::Vector2d& max) const;

 private:
  GridGeometry g_;
  std::vector<uint8_t> costs_;
};

// A costmap as nav_msgs/OccupancyGrid content (costmap_2d's translation), the whole of it or one box; and back.
OccupancyGridData toOccupancy(const Costmap& c);
GridPatch toPatch(const Costmap& c, const CellBox& box);
Costmap fromOccupancy(const OccupancyGridData& published);

}  // namespace costmap
}  // namespace fleet_mapping
