#pragma once
// Reads the simulator's settings from any ParamSource (config/sim.yaml holds the defaults users edit).
#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/sim/route.h"
#include "fleet_mapping/sim/simulation.h"

namespace fleet_mapping {
namespace sim {

DepthCameraSettings readCameraSettings(const ParamSource& p, const std::string& ns = "camera/");
// Reads and validates; throws SettingsError naming the field.
SimSettings readSimSettings(const ParamSource& p);
// The scripted drive: "route" as a flat [left, right, seconds, ...] list (required).
Route readRoute(const ParamSource& p);

}  // namespace sim
}  // namespace fleet_mapping
