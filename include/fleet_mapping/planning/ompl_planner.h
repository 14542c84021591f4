#pragma once
// The OMPL backend behind the same call as the wavefront: RRTConnect or RRT* (asymptotically optimal) in the
// plane, states valid where the inflated cost window is not blocked, paths shortcut by OMPL's simplifier.
// For comparison: the wavefront is the planner of record.
#include <Eigen/Core>

#include "fleet_mapping/common/occupancy_grid.h"
#include "fleet_mapping/planning/plan.h"
#include "fleet_mapping/planning/planner_settings.h"
#include "fleet_mapping/planning/search_grid.h"

namespace fleet_mapping {
namespace planning {

class OmplPlanner {
 public:
  explicit OmplPlanner(const PlannerSettings& s);  // s.backend: ompl_rrtconnect or ompl_rrtstar
  // On a raw map (inflated with the settings), or on a search grid the wavefront keeps.
  Plan plan(const OccupancyGridData& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) const;
  Plan plan(const SearchGrid& w, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) const;

 private:
  PlannerSettings s_;
};

}  // namespace planning
}  // namespace fleet_mapping
