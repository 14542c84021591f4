#pragma once
// Boxes of grid cells and rectangles of new cell values (map_msgs/OccupancyGridUpdate's content): what map
// updates, costmap layers and the planner pass around.
#include <cstdint>
#include <string>
#include <vector>

namespace fleet_mapping {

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

}  // namespace fleet_mapping
