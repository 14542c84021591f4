#pragma once
// What every planner returns: a status that says why when there is no path, and the path itself.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace fleet_mapping {
namespace planning {

enum class PlanStatus { Ok, NoMap, StartOutsideMap, GoalOutsideMap, GoalInObstacle, StartInObstacle, NoPath };

std::string toString(PlanStatus s);

struct Plan {
  PlanStatus status = PlanStatus::NoPath;
  std::vector<Eigen::Vector2d> path;  // metres, map frame, start first; empty unless Ok
  std::vector<Eigen::Vector2i> cells; // the unsmoothed cell path (wavefront)
  double length = 0.0;                // m along path
  size_t expanded = 0;                // cells taken off the queues
  std::string message;                // for people: what happened

  bool ok() const { return status == PlanStatus::Ok; }
};

double pathLength(const std::vector<Eigen::Vector2d>& path);

}  // namespace planning
}  // namespace fleet_mapping
