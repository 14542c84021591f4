#include "fleet_mapping/planning/planner_params.h"

#include <algorithm>
#include <cmath>

namespace fleet_mapping {
namespace planning {

PlannerSettings readPlannerSettings(const ParamSource& p) {
  PlannerSettings s;
  p.read("backend", s.backend);
  p.read("occupied_threshold", s.occupied_threshold);
  p.read("unknown_traversable", s.unknown_traversable);
  p.read("robot_radius", s.robot_radius);
  p.read("clearance", s.clearance);
  p.read("clearance_cost", s.clearance_cost);
  p.read("unknown_cost", s.unknown_cost);
  p.read("unknown_clearance", s.unknown_clearance);
  p.read("cost_scaling_factor", s.cost_scaling_factor);
  p.read("goal_directed", s.goal_directed);
  p.read("heuristic_weight", s.heuristic_weight);
  p.read("corridor_half_width", s.corridor_half_width);
  p.read("smooth", s.smooth);
  p.read("ompl_time_limit", s.ompl_time_limit);
  s.validate();
  return s;
}

FollowerSettings readFollowerSettings(const ParamSource& p) {
  FollowerSettings s;
  p.read("lookahead", s.lookahead);
  p.read("max_linear", s.max_linear);
  p.read("max_angular", s.max_angular);
  p.read("heading_gain", s.heading_gain);
  p.read("turn_in_place_angle", s.turn_in_place_angle);
  p.read("goal_tolerance", s.goal_tolerance);
  p.read("yaw_tolerance", s.yaw_tolerance);
  p.read("slow_radius", s.slow_radius);
  p.read("max_track_speed", s.max_track_speed);
  p.read("corner_cut", s.corner_cut);
  p.read("align_angle", s.align_angle);
  p.read("stall_window", s.stall.window);
  p.read("stall_min_travel", s.stall.min_travel);
  p.read("stall_min_turn", s.stall.min_turn);
  p.read("backoff_distance", s.backoff_distance);
  p.read("backoff_speed", s.backoff_speed);
  p.read("max_recoveries", s.max_recoveries);
  s.validate();
  return s;
}

bool pathBlocked(const costmap::Costmap& c, const std::vector<Eigen::Vector2d>& path, const PlannerSettings& s) {
  if (path.size() < 2 || c.width() <= 0) return false;
  const GridGeometry& g = c.geometry();
  for (size_t i = 1; i < path.size(); ++i) {
    const double len = (path[i] - path[i - 1]).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(len / (0.5 * g.resolution))));
    for (int k = (i == 1 ? 1 : 0); k <= steps; ++k) {
      const Eigen::Vector2d p = path[i - 1] + (path[i] - path[i - 1]) * (static_cast<double>(k) / steps);
      const Eigen::Vector2i q = g.cellOf(p);
      if (!g.inside(q.x(), q.y())) return true;
      const uint8_t v = c.cost(q.x(), q.y());
      if (v == costmap::kLethal) return true;
      const bool closed = v == costmap::kInscribed || (v == costmap::kNoInformation && !s.unknown_traversable);
      if (closed && (p - path.front()).norm() > s.robot_radius) return true;
    }
  }
  return false;
}

}  // namespace planning
}  // namespace fleet_mapping
