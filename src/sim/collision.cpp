#include "fleet_mapping/sim/collision.h"

#include <cmath>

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
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  auto toWorld = [&](const Eigen::Vector2d& b) {
    return Eigen::Vector2d(pose.x + c * b.x() - s * b.y(), pose.y + s * b.x() + c * b.y());
  };
  for (size_t i = 0; i < footprint.size(); ++i) {
    const Eigen::Vector2d a = toWorld(footprint[i]), b = toWorld(footprint[(i + 1) % footprint.size()]);
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / n);
      if (blocks(world.prisms, p, robot_height) || blocks(extra, p, robot_height) || world.grid_walls.occupiedAt(p))
        return true;
    }
  }
  return false;
}

}  // namespace sim
}  // namespace fleet_mapping
