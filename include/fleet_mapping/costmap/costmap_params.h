#pragma once
// Reads the layers' settings from any ParamSource: the plugins from ~<layer name>/, tests from config/costmap.yaml.
#include <string>

#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/costmap/inflation_layer.h"
#include "fleet_mapping/costmap/static_layer.h"

namespace fleet_mapping {
namespace costmap {

// Keys under prefix ("" or "static_layer/"); validated, throws SettingsError.
StaticLayerSettings readStaticLayerSettings(const ParamSource& p, const std::string& prefix = "");
InflationSettings readInflationSettings(const ParamSource& p, const std::string& prefix = "");

}  // namespace costmap
}  // namespace fleet_mapping
