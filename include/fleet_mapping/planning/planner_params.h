#pragma once
// Reads the planner's settings from any ParamSource (config/planner.yaml holds the defaults users edit).
#include <vector>

#include "fleet_mapping/common/occupancy_grid.h"
#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/planning/cost_window.h"
#include "fleet_mapping/planning/path_follower.h"
#include "fleet_mapping/planning/planner_settings.h"

namespace fleet_mapping {
namespace planning {

PlannerSettings readPlannerSettings(const ParamSource& p);  // validates; throws SettingsError
FollowerSettings readFollowerSettings(const ParamSource& p);  // validates; the node sets track_width from the URDF

// True when any segment of path (metres, map frame) crosses a cell the settings block on this grid:
// the map changed under the path and it must be planned again.
bool pathBlocked(const OccupancyGridData& grid, const std::vector<Eigen::Vector2d>& path, const PlannerSettings& s);

}  // namespace planning
}  // namespace fleet_mapping
