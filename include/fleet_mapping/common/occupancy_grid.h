#pragma once
// A plain 2D occupancy grid as nav_msgs/OccupancyGrid holds it: 0..100 occupancy, -1 unknown,
// row-major from the cell at origin (its corner, metres, map frame), rows along the grid's +y.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

namespace fleet_mapping {

// Where a grid's cells are: size, cell size and the pose of cell (0, 0)'s corner in the map frame.
// yaw is the origin's rotation (map_server's third origin value; 0 for nearly every map).
struct GridGeometry {
  int width = 0;
  int height = 0;
  double resolution = 0.05;                          // m per cell
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // corner of cell (0, 0)
  double yaw = 0.0;                                  // rad, rotation of the grid's axes

  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  size_t cells() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
  // Map-frame point in grid metres (the frame of cell (0, 0)'s corner) and back.
  Eigen::Vector2d toGrid(const Eigen::Vector2d& p) const {
    const double c = std::cos(yaw), s = std::sin(yaw), dx = p.x() - origin.x(), dy = p.y() - origin.y();
    return {c * dx + s * dy, -s * dx + c * dy};
  }
  Eigen::Vector2d fromGrid(const Eigen::Vector2d& q) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {origin.x() + c * q.x() - s * q.y(), origin.y() + s * q.x() + c * q.y()};
  }
  // The cell a map-frame point falls in (may be outside the grid) and a cell's centre.
  Eigen::Vector2i cellOf(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d q = toGrid(p) / resolution;
    return {static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y()))};
  }
  Eigen::Vector2d centreOf(const Eigen::Vector2i& c) const {
    return fromGrid(resolution * Eigen::Vector2d(c.x() + 0.5, c.y() + 0.5));
  }
  bool sameGeometry(const GridGeometry& o) const {
    return width == o.width && height == o.height && resolution == o.resolution && origin == o.origin && yaw == o.yaw;
  }
};

struct OccupancyGridData : GridGeometry {
  std::vector<int8_t> data;  // width * height

  int8_t at(int x, int y) const { return data[static_cast<size_t>(y) * width + x]; }
};

// The cells [x0, x0 + w) x [y0, y0 + h) of g (inside it), where they were.
inline OccupancyGridData cropGrid(const OccupancyGridData& g, int x0, int y0, int w, int h) {
  OccupancyGridData out;
  out.width = w, out.height = h, out.resolution = g.resolution, out.yaw = g.yaw;
  out.origin = g.fromGrid(g.resolution * Eigen::Vector2d(x0, y0));
  out.data.resize(out.cells());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) out.data[static_cast<size_t>(y) * w + x] = g.at(x0 + x, y0 + y);
  return out;
}

}  // namespace fleet_mapping
