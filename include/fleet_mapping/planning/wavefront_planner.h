#pragma once
// The thesis' flood-fill planner, made fast and its paths good: a wavefront from the goal (8-connected,
// integer costs, a bucket queue; ordered by cost + octile distance to the start when goal_directed) inside a
// window around start and goal that grows until a path appears or the window is the whole map; the path
// runs from the start down the wavefront to the goal, then line-of-sight shortcuts straighten it.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "fleet_mapping/common/occupancy_grid.h"
#include "fleet_mapping/planning/cost_window.h"
#include "fleet_mapping/planning/plan.h"
#include "fleet_mapping/planning/planner_settings.h"

namespace fleet_mapping {
namespace planning {

class WavefrontPlanner {
 public:
  explicit WavefrontPlanner(const PlannerSettings& s);
  // The map to plan on; inflated windows are kept and reused until the next setMap.
  void setMap(const OccupancyGridData& grid);
  // start and goal in metres, map frame.
  Plan plan(const Eigen::Vector2d& start, const Eigen::Vector2d& goal);
  // setMap + plan: for a map that changes every time.
  Plan plan(const OccupancyGridData& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal);

 private:
  // The inflated window [x0, x1) x [y0, y1): the cached one when it covers it, else a new one (then cached).
  const CostWindow& window(int x0, int y0, int x1, int y1);
  // One flood fill inside the window; true when it reached the start. Fills cells (start -> goal).
  bool search(const CostWindow& w, const Eigen::Vector2i& start, const Eigen::Vector2i& goal, Plan& plan);

  PlannerSettings s_;
  OccupancyGridData grid_;
  std::unique_ptr<CostWindow> cached_;
  std::vector<int32_t> g_, parent_;  // reused between plans
  std::vector<std::vector<int32_t>> buckets_;
};

// Greedy line-of-sight shortcuts over cells the window does not block; keeps the ends.
std::vector<Eigen::Vector2i> shortcut(const std::vector<Eigen::Vector2i>& cells, const CostWindow& w);
bool lineOfSight(const Eigen::Vector2i& a, const Eigen::Vector2i& b, const CostWindow& w);

}  // namespace planning
}  // namespace fleet_mapping
