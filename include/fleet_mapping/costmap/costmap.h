#pragma once
// The master grid of costs (costmap_2d's values, uint8 per cell) and the cell boxes layers update.
#include <cstdint>
#include <string>
#include <vector>

#include "fleet_mapping/common/occupancy_grid.h"
#include "fleet_mapping/costmap/cost_values.h"

namespace fleet_mapping {
namespace costmap {

// Cells [x0, x1) x [y0, y1).
struct CellBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

  bool empty() const { return x1 <= x0 || y1 <= y0; }
  int width() const { return empty() ? 0 : x1 - x0; }
  int height() const { return empty() ? 0 : y1 - y0; }
  bool contains(int x, int y) const { return x >= x0 && y >= y0 && x < x1 && y < y1; }
  CellBox grown(int cells) const { return {x0 - cells, y0 - cells, x1 + cells, y1 + cells}; }
  CellBox clipped(int width, int height) const;
  CellBox united(const CellBox& o) const;  // the smallest box holding both (an empty one adds nothing)
};

// A rectangle of new cell values for a grid (map_msgs/OccupancyGridUpdate's content).
struct GridPatch {
  int x = 0, y = 0, width = 0, height = 0;
  std::vector<int8_t> data;  // width * height, row-major

  CellBox box() const { return {x, y, x + width, y + height}; }
  // Empty when it fits a grid of that size; else what is wrong with it.
  std::string problemFor(int grid_width, int grid_height) const;
};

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
