#include "fleet_mapping/sim/grid_walls.h"

#include <cmath>
#include <limits>

#include "fleet_mapping/sim/prism.h"

namespace fleet_mapping {
namespace sim {

GridWalls::GridWalls(int width, int height, double resolution, const Eigen::Vector2d& origin,
                     double wall_height, std::vector<uint8_t> occupied)
    : width_(width),
      height_(height),
      resolution_(resolution),
      origin_(origin),
      wall_height_(wall_height),
      occupied_(std::move(occupied)) {}

bool GridWalls::occupiedCell(int ix, int iy) const {
  if (ix < 0 || iy < 0 || ix >= width_ || iy >= height_) return false;
  return occupied_[static_cast<size_t>(iy) * width_ + ix] != 0;
}

bool GridWalls::occupiedAt(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d c = (p - origin_) / resolution_;
  return occupiedCell(static_cast<int>(std::floor(c.x())), static_cast<int>(std::floor(c.y())));
}

// Amanatides-Woo traversal; consecutive occupied cells are merged into one run.
void GridWalls::visitRuns(const Eigen::Vector2d& o, const Eigen::Vector2d& d, double max_t,
                          const std::function<bool(double, double)>& visit) const {
  if (empty()) return;
  const Eigen::Vector2d g = (o - origin_) / resolution_;
  int ix = static_cast<int>(std::floor(g.x())), iy = static_cast<int>(std::floor(g.y()));
  const int sx = d.x() >= 0 ? 1 : -1, sy = d.y() >= 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double dtx = std::abs(d.x()) > 1e-12 ? resolution_ / std::abs(d.x()) : inf;
  const double dty = std::abs(d.y()) > 1e-12 ? resolution_ / std::abs(d.y()) : inf;
  double tx = std::abs(d.x()) > 1e-12 ? ((sx > 0 ? ix + 1 - g.x() : g.x() - ix) * resolution_) / std::abs(d.x()) : inf;
  double ty = std::abs(d.y()) > 1e-12 ? ((sy > 0 ? iy + 1 - g.y() : g.y() - iy) * resolution_) / std::abs(d.y()) : inf;
  double t = 0.0, run_start = -1.0;
  while (t <= max_t) {
    const double t_next = std::min(tx, ty);
    const bool occ = occupiedCell(ix, iy);
    if (occ && run_start < 0.0) run_start = t;
    if (!occ && run_start >= 0.0) {
      if (!visit(run_start, t)) return;
      run_start = -1.0;
    }
    t = t_next;
    if (tx < ty) {
      ix += sx;
      tx += dtx;
    } else {
      iy += sy;
      ty += dty;
    }
    const bool outside = (ix < 0 && sx < 0) || (iy < 0 && sy < 0) || (ix >= width_ && sx > 0) ||
                         (iy >= height_ && sy > 0);
    if (outside && run_start < 0.0) return;
  }
  if (run_start >= 0.0) visit(run_start, t);
}

bool GridWalls::intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_t, double& t_hit) const {
  const double h = d.head<2>().norm();
  if (h < 1e-12) {
    if (!occupiedAt(o.head<2>())) return false;
    return zSlabEntry(0.0, max_t, o.z(), d.z(), 0.0, wall_height_, t_hit) && t_hit <= max_t;
  }
  // Runs are found in horizontal distance; t along the ray is that over h.
  const Eigen::Vector2d u = d.head<2>() / h;
  const double slope = d.z() / h;
  bool hit = false;
  visitRuns(o.head<2>(), u, max_t * h, [&](double r0, double r1) {
    double th;
    if (zSlabEntry(r0, r1, o.z(), slope, 0.0, wall_height_, th)) {
      t_hit = th / h;
      hit = true;
    }
    return !hit;
  });
  return hit;
}

}  // namespace sim
}  // namespace fleet_mapping
