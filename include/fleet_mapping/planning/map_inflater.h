#pragma once
// A raw occupancy map made into a costmap for the planner, by the costmap's own static and inflation layers
// with the planner's settings: obstacles at occupied_threshold, inscribed out to robot_radius, costs decaying
// by cost_scaling_factor out to robot_radius + clearance. Patches re-inflate only their box.
#include <memory>
#include <string>

#include "fleet_mapping/costmap/inflation_layer.h"
#include "fleet_mapping/costmap/layered_costmap.h"
#include "fleet_mapping/costmap/static_layer.h"
#include "fleet_mapping/planning/planner_settings.h"

namespace fleet_mapping {
namespace planning {

class MapInflater {
 public:
  explicit MapInflater(const PlannerSettings& s);
  // A whole map; returns the box rewritten (all of it).
  costmap::CellBox setMap(const OccupancyGridData& map);
  // A patch of new values; false (why set, nothing changed) when it does not fit the map.
  bool applyUpdate(const costmap::GridPatch& patch, costmap::CellBox& changed, std::string& why);
  const costmap::Costmap& costmap() const { return layered_.costmap(); }

 private:
  costmap::LayeredCostmap layered_;
  std::shared_ptr<costmap::StaticLayer> static_;
  std::shared_ptr<costmap::InflationLayer> inflation_;
};

}  // namespace planning
}  // namespace fleet_mapping
