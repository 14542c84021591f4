#pragma once
// The infrastructure cameras' settings from a ParamSource (ROS params in nodes, YAML in tests): keys as in
// config/infrastructure.yaml; every reader validates what it read.
#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/infrastructure/map_obstacle_edits.h"
#include "fleet_mapping/infrastructure/obstacle_locator.h"
#include "fleet_mapping/infrastructure/obstacle_tracker.h"

namespace fleet_mapping {
namespace infrastructure {

LocatorSettings readLocatorSettings(const ParamSource& p, const std::string& prefix = "");
TrackerSettings readTrackerSettings(const ParamSource& p, const std::string& prefix = "");
MapEditSettings readMapEditSettings(const ParamSource& p, const std::string& prefix = "");

}  // namespace infrastructure
}  // namespace fleet_mapping
