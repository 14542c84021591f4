#pragma once
// Reads the planner's settings from any ParamSource (config/planner.yaml holds the defaults users edit).
#include <vector>

#include "fleet_mapping/common/occupancy_grid.h"
#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/costmap/costmap.h"
#include "fleet_mapping/planning/path_follower.h"
#include "fleet_mapping/planning/planner_settings.h"

namespace fleet_mapping {
namespace planning {

PlannerSettings readPlannerSettings(const ParamSource& p);  // validates; throws SettingsError
FollowerSettings readFollowerSettings(const ParamSource& p);  // validates; the node sets track_width from the URDF

// True when path (metres, map frame) crosses a lethal cell of the costmap, or an inscribed one (or unknown, when
// not traversable) farther than robot_radius from its start (the robot may stand in that zone when it sets
// off): the map changed under the path and it must be planned again.
bool pathBlocked(const costmap::Costmap& c, const std::vector<Eigen::Vector2d>& path, const PlannerSettings& s);

}  // namespace planning
}  // namespace fleet_mapping
