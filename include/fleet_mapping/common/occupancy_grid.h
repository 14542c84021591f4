#pragma once
// A plain 2D occupancy grid as nav_msgs/OccupancyGrid holds it: 0..100 occupancy, -1 unknown,
// row-major from the cell at origin (its corner, metres, map frame), rows along +y.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace fleet_mapping {

struct OccupancyGridData {
  int width = 0;
  int height = 0;
  double resolution = 0.05;                          // m per cell
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // corner of cell (0, 0)
  std::vector<int8_t> data;                          // width * height

  int8_t at(int x, int y) const { return data[static_cast<size_t>(y) * width + x]; }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
};

}  // namespace fleet_mapping
