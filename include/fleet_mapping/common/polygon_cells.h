#pragma once
// The cells of a grid whose centres lie inside a polygon (map frame, even-odd rule), as row spans: one scanline
// per row through the cells' centres. Points that are not finite make it empty; far-off polygons are clipped.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "fleet_mapping/common/grid_patch.h"
#include "fleet_mapping/common/occupancy_grid.h"

namespace fleet_mapping {

// Calls span(y, x_first, x_last) for every row y of clip that has cells inside (x_last included).
template <class Span>
void forEachPolygonSpan(const GridGeometry& g, const std::vector<Eigen::Vector2d>& polygon, const CellBox& clip,
                        Span span) {
  if (polygon.size() < 3) return;
  std::vector<Eigen::Vector2d> q;  // in cells
  double lo = 1e300, hi = -1e300;
  for (const Eigen::Vector2d& p : polygon) {
    if (!p.allFinite()) return;
    q.push_back(g.toGrid(p) / g.resolution);
    lo = std::min(lo, q.back().y()), hi = std::max(hi, q.back().y());
  }
  const int y0 = static_cast<int>(std::max<double>(clip.y0, std::floor(lo)));
  const int y1 = static_cast<int>(std::min<double>(clip.y1, std::ceil(hi)));
  std::vector<double> xs;
  for (int y = y0; y < y1; ++y) {
    const double yc = y + 0.5;
    xs.clear();
    for (size_t i = 0, j = q.size() - 1; i < q.size(); j = i++)
      if ((q[i].y() > yc) != (q[j].y() > yc))
        xs.push_back(q[j].x() + (yc - q[j].y()) * (q[i].x() - q[j].x()) / (q[i].y() - q[j].y()));
    std::sort(xs.begin(), xs.end());
    for (size_t k = 0; k + 1 < xs.size(); k += 2) {  // cells whose centre x + 0.5 lies in [xs[k], xs[k + 1]]
      const int a = static_cast<int>(std::max<double>(clip.x0, std::ceil(xs[k] - 0.5)));
      const int b = static_cast<int>(std::min<double>(clip.x1 - 1, std::floor(xs[k + 1] - 0.5)));
      if (a <= b) span(y, a, b);
    }
  }
}

}  // namespace fleet_mapping
