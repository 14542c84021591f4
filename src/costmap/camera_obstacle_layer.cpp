#include "fleet_mapping/costmap/camera_obstacle_layer.h"

#include <algorithm>
#include <cmath>

namespace fleet_mapping {
namespace costmap {

namespace {

Bounds boundsOf(const Polygon& p) {
  Bounds b;
  for (const Eigen::Vector2d& v : p) b.include(v.x(), v.y());
  return b;
}

}  // namespace

void CameraObstacleLayer::setObstacle(const std::string& id, const Polygon& footprint) {
  auto it = obstacles_.find(id);
  if (it != obstacles_.end()) pending_.include(boundsOf(it->second));
  pending_.include(boundsOf(footprint));
  obstacles_[id] = footprint;
}

void CameraObstacleLayer::removeObstacle(const std::string& id) {
  auto it = obstacles_.find(id);
  if (it == obstacles_.end()) return;
  pending_.include(boundsOf(it->second));
  obstacles_.erase(it);
}

void CameraObstacleLayer::updateBounds(double, double, double, Bounds& bounds) {
  bounds.include(pending_);
  pending_ = Bounds();
}

void CameraObstacleLayer::updateCosts(Costmap& master, const CellBox& box) {
  for (const auto& o : obstacles_) fillPolygon(master, o.second, box, kLethal);
}

void CameraObstacleLayer::reset() {
  pending_.include(allFootprints());
  obstacles_.clear();
}

Bounds CameraObstacleLayer::allFootprints() const {
  Bounds b;
  for (const auto& o : obstacles_) b.include(boundsOf(o.second));
  return b;
}

// Scanlines through the cells' centres: on each row, the spans between pairs of edge crossings (even-odd).
void fillPolygon(Costmap& c, const Polygon& polygon, const CellBox& box, uint8_t value) {
  if (polygon.size() < 3) return;
  const GridGeometry& g = c.geometry();
  std::vector<Eigen::Vector2d> q;  // in cells
  double lo = 1e300, hi = -1e300;
  for (const Eigen::Vector2d& p : polygon) {
    q.push_back(g.toGrid(p) / g.resolution);
    lo = std::min(lo, q.back().y()), hi = std::max(hi, q.back().y());
  }
  const CellBox clip = box.clipped(c.width(), c.height());
  const int y0 = std::max(clip.y0, static_cast<int>(std::floor(lo))), y1 = std::min(clip.y1, static_cast<int>(std::ceil(hi)));
  std::vector<double> xs;
  for (int y = y0; y < y1; ++y) {
    const double yc = y + 0.5;
    xs.clear();
    for (size_t i = 0, j = q.size() - 1; i < q.size(); j = i++)
      if ((q[i].y() > yc) != (q[j].y() > yc))
        xs.push_back(q[j].x() + (yc - q[j].y()) * (q[i].x() - q[j].x()) / (q[i].y() - q[j].y()));
    std::sort(xs.begin(), xs.end());
    for (size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Cells whose centre x + 0.5 lies in [xs[k], xs[k + 1]].
      const int a = std::max(clip.x0, static_cast<int>(std::ceil(xs[k] - 0.5)));
      const int b = std::min(clip.x1 - 1, static_cast<int>(std::floor(xs[k + 1] - 0.5)));
      if (a <= b) std::fill_n(&c.costs()[c.index(a, y)], b - a + 1, value);
    }
  }
}

}  // namespace costmap
}  // namespace fleet_mapping
