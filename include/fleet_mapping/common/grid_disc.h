#pragma once
// The cells of a grid whose centres lie within radius of a point (a robot's footprint stamped into a map).
#include <Eigen/Core>
#include <cmath>

#include "fleet_mapping/common/occupancy_grid.h"

namespace fleet_mapping {

// f(x, y) for every cell inside g whose centre is within radius of at.
template <class F>
void forEachCellWithin(const GridGeometry& g, const Eigen::Vector2d& at, double radius, F f) {
  const Eigen::Vector2i c = g.cellOf(at);
  const int n = static_cast<int>(std::ceil(radius / g.resolution));
  for (int y = c.y() - n; y <= c.y() + n; ++y)
    for (int x = c.x() - n; x <= c.x() + n; ++x)
      if (g.inside(x, y) && (g.centreOf({x, y}) - at).norm() <= radius) f(x, y);
}

}  // namespace fleet_mapping
