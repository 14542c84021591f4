#include "fleet_mapping/planning/planner_settings.h"

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace planning {

void PlannerSettings::validate() const {
  require(backend == "wavefront" || backend == "ompl_rrtconnect" || backend == "ompl_rrtstar", "backend",
          "must be wavefront, ompl_rrtconnect or ompl_rrtstar, not '" + backend + "'");
  require(occupied_threshold >= 1 && occupied_threshold <= 100, "occupied_threshold", "must be in 1..100");
  require(robot_radius >= 0.0 && robot_radius < 5.0, "robot_radius", "must be in [0, 5) m");
  require(clearance >= 0.0, "clearance", "must be >= 0 m");
  require(clearance_cost >= 0 && clearance_cost <= 200, "clearance_cost", "must be in 0..200");
  require(unknown_clearance >= 0.0, "unknown_clearance", "must be >= 0 m");
  require(unknown_cost >= 0 && maxCellCost() <= 200, "unknown_cost", "must be >= 0, and clearance_cost + unknown_cost <= 200");
  require(cost_scaling_factor >= 0.0 && cost_scaling_factor < 1e3, "cost_scaling_factor", "must be in [0, 1000) 1/m");
  require(ompl_time_limit > 0.0, "ompl_time_limit", "must be > 0 s");
  require(corridor_half_width > 0.0 && corridor_half_width <= 1e3, "corridor_half_width", "must be in (0, 1000] m");
  require(heuristic_weight >= 1.0 && heuristic_weight <= 4.0, "heuristic_weight", "must be in 1..4");
}

}  // namespace planning
}  // namespace fleet_mapping
