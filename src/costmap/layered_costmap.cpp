#include "fleet_mapping/costmap/layered_costmap.h"

#include <algorithm>
#include <cstdio>

#include "fleet_mapping/costmap/footprint.h"

namespace fleet_mapping {
namespace costmap {

LayeredCostmap::LayeredCostmap(bool track_unknown)
    : default_(track_unknown ? kNoInformation : kFreeSpace),
      warn_([](const std::string& m) { std::fprintf(stderr, "costmap: %s\n", m.c_str()); }) {}

void LayeredCostmap::addLayer(const std::shared_ptr<Layer>& layer, const std::string& name) {
  // Keep inflating layers last: insert before the first one unless this one inflates too.
  auto at = layer->inflates() ? layers_.end()
                              : std::find_if(layers_.begin(), layers_.end(), [](const auto& l) { return l->inflates(); });
  layers_.insert(at, layer);
  layer->initialize(this, name);
  if (!footprint_.empty()) layer->onFootprintChanged();
}

void LayeredCostmap::resizeMap(const GridGeometry& g) {
  master_.resize(g, default_);
  for (const auto& l : layers_) l->matchSize();
}

CellBox LayeredCostmap::updateMap(double robot_x, double robot_y, double robot_yaw) {
  Bounds bounds;
  for (const auto& l : layers_) {
    if (!l->enabled()) continue;
    Bounds grown = bounds;
    l->updateBounds(robot_x, robot_y, robot_yaw, grown);
    if (!grown.contains(bounds)) warn_("layer '" + l->name() + "' shrank the update bounds (ignored: they may only grow)");
    bounds.include(grown);
  }
  if (bounds.empty()) return {};
  const CellBox box = master_.cellsCovering({bounds.min_x, bounds.min_y}, {bounds.max_x, bounds.max_y});
  if (box.empty()) return {};
  master_.fill(box, default_);
  for (const auto& l : layers_)
    if (l->enabled()) l->updateCosts(master_, box);
  return box;
}

void LayeredCostmap::setFootprint(const std::vector<Eigen::Vector2d>& polygon) {
  footprint_ = polygon;
  inscribed_ = costmap::inscribedRadius(polygon);
  circumscribed_ = costmap::circumscribedRadius(polygon);
  for (const auto& l : layers_) l->onFootprintChanged();
}

bool LayeredCostmap::isCurrent() const {
  return std::all_of(layers_.begin(), layers_.end(), [](const auto& l) { return !l->enabled() || l->isCurrent(); });
}

}  // namespace costmap
}  // namespace fleet_mapping
