#include "fleet_mapping/planning/map_inflater.h"

#include "fleet_mapping/costmap/footprint.h"

namespace fleet_mapping {
namespace planning {

namespace fc = costmap;

MapInflater::MapInflater(const PlannerSettings& s) : layered_(true) {
  fc::StaticLayerSettings map;
  map.lethal_cost_threshold = s.occupied_threshold;
  fc::InflationSettings inflation;
  inflation.inflation_radius = s.robot_radius + s.clearance;
  inflation.cost_scaling_factor = s.cost_scaling_factor;
  inflation.keep_unknown = !s.unknown_traversable;  // unknown_clearance measures from every unseen cell
  static_ = std::make_shared<fc::StaticLayer>(map);
  inflation_ = std::make_shared<fc::InflationLayer>(inflation);
  layered_.addLayer(static_, "static");
  layered_.addLayer(inflation_, "inflation");
  layered_.setFootprint(fc::circleFootprint(s.robot_radius));
  inflation_->setInscribedRadius(s.robot_radius);  // the circle itself, not its 16-gon's inscribed radius
}

fc::CellBox MapInflater::setMap(const OccupancyGridData& map) {
  static_->setMap(map);
  return layered_.updateMap(0.0, 0.0, 0.0);
}

bool MapInflater::applyUpdate(const fc::GridPatch& patch, fc::CellBox& changed, std::string& why) {
  if (!static_->applyUpdate(patch, why)) return false;
  changed = layered_.updateMap(0.0, 0.0, 0.0);
  return true;
}

}  // namespace planning
}  // namespace fleet_mapping
