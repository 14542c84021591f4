#include "fleet_mapping/costmap/costmap_params.h"

namespace fleet_mapping {
namespace costmap {

StaticLayerSettings readStaticLayerSettings(const ParamSource& p, const std::string& prefix) {
  StaticLayerSettings s;
  p.read(prefix + "track_unknown_space", s.track_unknown_space);
  p.read(prefix + "use_maximum", s.use_maximum);
  p.read(prefix + "lethal_cost_threshold", s.lethal_cost_threshold);
  p.read(prefix + "unknown_cost_value", s.unknown_cost_value);
  p.read(prefix + "trinary_costmap", s.trinary_costmap);
  s.validate();
  return s;
}

InflationSettings readInflationSettings(const ParamSource& p, const std::string& prefix) {
  InflationSettings s;
  p.read(prefix + "inflation_radius", s.inflation_radius);
  p.read(prefix + "cost_scaling_factor", s.cost_scaling_factor);
  p.read(prefix + "inflate_unknown", s.inflate_unknown);
  s.validate();
  return s;
}

}  // namespace costmap
}  // namespace fleet_mapping
