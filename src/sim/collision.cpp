#include "fleet_mapping/sim/collision.h"

#include <cmath>

#include "fleet_mapping/common/pose_lift.h"

namespace fleet_mapping {
namespace sim {
namespace {

bool blocks(const std::vector<Prism>& prisms, const Eigen::Vector2d& p, double robot_height) {
  for (const Prism& q : prisms)
    if (q.zmin < robot_height && q.zmax > 0.0 && q.containsXY(p)) return true;
  return false;
}

}  // namespace

bool footprintCollides(const World& world, const std::vector<Prism>& extra,
                       const std::vector<Eigen::Vector2d>& footprint, const Pose2D& pose, double robot_height,
                       double spacing) {
  for (size_t i = 0; i < footprint.size(); ++i) {
    const Eigen::Vector2d a = transformPoint(pose, footprint[i]), b = transformPoint(pose, footprint[(i + 1) % footprint.size()]);
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / n);
      if (blocks(world.prisms, p, robot_height) || blocks(extra, p, robot_height) || world.grid_walls.occupiedAt(p))
        return true;
    }
  }
  return false;
}

std::vector<Eigen::Vector2d> grownFootprint(const std::vector<Eigen::Vector2d>& footprint, double d) {
  const size_t n = footprint.size();
  if (n < 3 || d == 0.0) return footprint;
  double area2 = 0.0;  // twice the signed area: the winding tells which side is out
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d &a = footprint[i], &b = footprint[(i + 1) % n];
    area2 += a.x() * b.y() - b.x() * a.y();
  }
  const double out = area2 > 0.0 ? 1.0 : -1.0;
  auto normal = [&](size_t i) {  // outward unit normal of edge i -> i+1
    const Eigen::Vector2d e = (footprint[(i + 1) % n] - footprint[i]).normalized();
    return Eigen::Vector2d(out * e.y(), -out * e.x());
  };
  std::vector<Eigen::Vector2d> grown(n);
  for (size_t i = 0; i < n; ++i) {  // vertex i joins edges i-1 and i: move it along both normals
    const Eigen::Vector2d n0 = normal((i + n - 1) % n), n1 = normal(i);
    const Eigen::Vector2d bisector = n0 + n1;
    grown[i] = footprint[i] + bisector * (2.0 * d / bisector.squaredNorm());
  }
  return grown;
}

double footprintClearance(const World& world, const std::vector<Eigen::Vector2d>& footprint, const Pose2D& pose,
                          double robot_height, double max_distance, double tolerance) {
  auto touches = [&](double d) {
    return footprintCollides(world, {}, grownFootprint(footprint, d), pose, robot_height, tolerance);
  };
  if (touches(0.0)) return 0.0;
  if (!touches(max_distance)) return max_distance;
  double lo = 0.0, hi = max_distance;
  while (hi - lo > tolerance) (touches(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
  return lo;
}

}  // namespace sim
}  // namespace fleet_mapping
