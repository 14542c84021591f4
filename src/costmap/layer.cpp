#include "fleet_mapping/costmap/layer.h"

#include <algorithm>

namespace fleet_mapping {
namespace costmap {

void Bounds::include(double x, double y) {
  min_x = std::min(min_x, x), min_y = std::min(min_y, y);
  max_x = std::max(max_x, x), max_y = std::max(max_y, y);
}

void Bounds::include(const Bounds& b) {
  if (b.empty()) return;
  include(b.min_x, b.min_y);
  include(b.max_x, b.max_y);
}

bool Bounds::contains(const Bounds& b) const {
  return b.empty() || (b.min_x >= min_x && b.min_y >= min_y && b.max_x <= max_x && b.max_y <= max_y);
}

Bounds Bounds::everything() { return {-1e29, -1e29, 1e29, 1e29}; }

void Layer::initialize(LayeredCostmap* parent, const std::string& name) {
  parent_ = parent;
  name_ = name;
  onInitialize();
}

}  // namespace costmap
}  // namespace fleet_mapping
