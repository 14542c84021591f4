#include "fleet_mapping/planning/plan.h"

namespace fleet_mapping {
namespace planning {

std::string toString(PlanStatus s) {
  switch (s) {
    case PlanStatus::Ok: return "ok";
    case PlanStatus::NoMap: return "no map yet";
    case PlanStatus::StartOutsideMap: return "start outside the map";
    case PlanStatus::GoalOutsideMap: return "goal outside the map";
    case PlanStatus::GoalInObstacle: return "goal in an obstacle (or nearer one than the robot's radius)";
    case PlanStatus::StartInObstacle: return "start inside an obstacle";
    case PlanStatus::NoPath: return "no path";
  }
  return "?";
}

double pathLength(const std::vector<Eigen::Vector2d>& path) {
  double d = 0.0;
  for (size_t i = 1; i < path.size(); ++i) d += (path[i] - path[i - 1]).norm();
  return d;
}

}  // namespace planning
}  // namespace fleet_mapping
