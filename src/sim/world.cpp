#include "fleet_mapping/sim/world.h"

#include <limits>

namespace fleet_mapping {
namespace sim {

void World::boundsXY(Eigen::Vector2d& lo, Eigen::Vector2d& hi) const {
  lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (const Prism& p : prisms) {
    const Eigen::Vector2d r = p.halfExtentXY();
    lo = lo.cwiseMin(p.center - r);
    hi = hi.cwiseMax(p.center + r);
  }
  if (!grid_walls.empty()) {
    const Eigen::Vector2d size(grid_walls.width() * grid_walls.resolution(),
                               grid_walls.height() * grid_walls.resolution());
    lo = lo.cwiseMin(grid_walls.origin());
    hi = hi.cwiseMax(grid_walls.origin() + size);
  }
  for (const RobotSpawn& r : robots) {
    lo = lo.cwiseMin(Eigen::Vector2d(r.pose.x, r.pose.y));
    hi = hi.cwiseMax(Eigen::Vector2d(r.pose.x, r.pose.y));
  }
  if (lo.x() > hi.x()) lo = hi = Eigen::Vector2d::Zero();
}

const RobotSpawn* World::findRobot(const std::string& name) const {
  for (const RobotSpawn& r : robots)
    if (r.name == name) return &r;
  return nullptr;
}

}  // namespace sim
}  // namespace fleet_mapping
