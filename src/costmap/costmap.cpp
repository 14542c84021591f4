#include "fleet_mapping/costmap/costmap.h"

#include <algorithm>
#include <cmath>

namespace fleet_mapping {
namespace costmap {

void Costmap::resize(const GridGeometry& g, uint8_t fill) {
  g_ = g;
  costs_.assign(g.cells(), fill);
}

void Costmap::fill(const CellBox& box, uint8_t value) {
  const CellBox b = box.clipped(g_.width, g_.height);
  for (int y = b.y0; y < b.y1; ++y) std::fill_n(&costs_[index(b.x0, y)], b.width(), value);
}

CellBox Costmap::cellsCovering(const Eigen::Vector2d& min, const Eigen::Vector2d& max) const {
  if (g_.width <= 0 || g_.height <= 0) return {};
  // The four corners in grid metres (a rotated origin turns the box): their cell box holds it all.
  double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
  for (const Eigen::Vector2d& c : {min, max, Eigen::Vector2d(min.x(), max.y()), Eigen::Vector2d(max.x(), min.y())}) {
    const Eigen::Vector2d q = g_.toGrid(c) / g_.resolution;
    lo_x = std::min(lo_x, q.x()), lo_y = std::min(lo_y, q.y()), hi_x = std::max(hi_x, q.x()), hi_y = std::max(hi_y, q.y());
  }
  auto cell = [](double v) { return static_cast<int>(std::max(-1e9, std::min(1e9, std::floor(v)))); };
  return CellBox{cell(lo_x), cell(lo_y), cell(hi_x) + 1, cell(hi_y) + 1}.clipped(g_.width, g_.height);
}

OccupancyGridData toOccupancy(const Costmap& c) {
  OccupancyGridData g;
  static_cast<GridGeometry&>(g) = c.geometry();
  g.data.resize(c.costs().size());
  std::transform(c.costs().begin(), c.costs().end(), g.data.begin(), costToOccupancy);
  return g;
}

GridPatch toPatch(const Costmap& c, const CellBox& box) {
  const CellBox b = box.clipped(c.width(), c.height());
  GridPatch p{b.x0, b.y0, b.width(), b.height(), {}};
  p.data.reserve(static_cast<size_t>(b.width()) * b.height());
  for (int y = b.y0; y < b.y1; ++y)
    for (int x = b.x0; x < b.x1; ++x) p.data.push_back(costToOccupancy(c.cost(x, y)));
  return p;
}

Costmap fromOccupancy(const OccupancyGridData& published) {
  Costmap c(published, kNoInformation);
  std::transform(published.data.begin(), published.data.end(), c.costs().begin(), occupancyToCost);
  return c;
}

}  // namespace costmap
}  // namespace fleet_mapping
