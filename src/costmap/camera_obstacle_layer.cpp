#include "fleet_mapping/costmap/camera_obstacle_layer.h"

#include <algorithm>
#include <cmath>

#include "fleet_mapping/common/polygon_cells.h"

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
  if (it != obstacles_.end() && it->second == footprint) return;  // not moved: nothing to redo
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

void fillPolygon(Costmap& c, const Polygon& polygon, const CellBox& box, uint8_t value) {
  forEachPolygonSpan(c.geometry(), polygon, box.clipped(c.width(), c.height()),
                     [&](int y, int a, int b) { std::fill_n(&c.costs()[c.index(a, y)], b - a + 1, value); });
}

}  // namespace costmap
}  // namespace fleet_mapping
