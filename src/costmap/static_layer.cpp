#include "fleet_mapping/costmap/static_layer.h"

#include <algorithm>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/costmap/layered_costmap.h"

namespace fleet_mapping {
namespace costmap {

void StaticLayerSettings::validate() const {
  require(lethal_cost_threshold >= 1 && lethal_cost_threshold <= 100, "lethal_cost_threshold", "must be 1..100");
  require(unknown_cost_value >= -1 && unknown_cost_value <= 100, "unknown_cost_value", "must be -1..100");
}

StaticLayer::StaticLayer(const StaticLayerSettings& s) : s_(s) { s_.validate(); }

void StaticLayer::setSettings(const StaticLayerSettings& s) {
  s.validate();
  s_ = s;
  if (!has_map_) return;
  interpretInto(occupancy_, nullptr);
  markChanged({0, 0, map_geometry_.width, map_geometry_.height});
}

// costmap_2d's StaticLayer::interpretValue.
uint8_t StaticLayer::interpret(int8_t v) const {
  if (v == s_.unknown_cost_value) return s_.track_unknown_space ? kNoInformation : kFreeSpace;
  if (v < 0) return s_.track_unknown_space ? kNoInformation : kFreeSpace;  // any other negative value
  if (v >= s_.lethal_cost_threshold) return kLethal;
  if (s_.trinary_costmap) return kFreeSpace;
  return static_cast<uint8_t>(static_cast<double>(v) / s_.lethal_cost_threshold * kLethal);
}

void StaticLayer::setMap(const OccupancyGridData& map) {
  map_geometry_ = map;
  occupancy_ = map.data;
  costs_.resize(occupancy_.size());
  interpretInto(occupancy_, nullptr);
  has_map_ = true;
  if (parent_ && !parent_->costmap().geometry().sameGeometry(map_geometry_)) parent_->resizeMap(map_geometry_);
  markChanged({0, 0, map.width, map.height});
}

bool StaticLayer::applyUpdate(const GridPatch& patch, std::string& why) {
  if (!has_map_) return why = "an update before any map", false;
  why = patch.problemFor(map_geometry_.width, map_geometry_.height);
  if (!why.empty()) return false;
  for (int r = 0; r < patch.height; ++r)
    std::copy_n(&patch.data[static_cast<size_t>(r) * patch.width], patch.width,
                &occupancy_[static_cast<size_t>(patch.y + r) * map_geometry_.width + patch.x]);
  interpretInto(patch.data, &patch);
  markChanged(patch.box());
  return true;
}

// Costs for the whole map (patch null) or for one patch's cells.
void StaticLayer::interpretInto(const std::vector<int8_t>& src, const GridPatch* patch) {
  if (!patch) {
    std::transform(src.begin(), src.end(), costs_.begin(), [this](int8_t v) { return interpret(v); });
    return;
  }
  for (int r = 0; r < patch->height; ++r) {
    const int8_t* in = &src[static_cast<size_t>(r) * patch->width];
    uint8_t* out = &costs_[static_cast<size_t>(patch->y + r) * map_geometry_.width + patch->x];
    for (int c = 0; c < patch->width; ++c) out[c] = interpret(in[c]);
  }
}

void StaticLayer::markChanged(const CellBox& box) { changed_ = changed_.united(box); }

void StaticLayer::updateBounds(double, double, double, Bounds& bounds) {
  if (!has_map_ || changed_.empty()) return;
  const double r = map_geometry_.resolution;
  // The changed cells' corners in the map frame (the grid may be rotated).
  for (int cx : {changed_.x0, changed_.x1})
    for (int cy : {changed_.y0, changed_.y1}) {
      const Eigen::Vector2d p = map_geometry_.fromGrid(r * Eigen::Vector2d(cx, cy));
      bounds.include(p.x(), p.y());
    }
  changed_ = {};
}

void StaticLayer::updateCosts(Costmap& master, const CellBox& box) {
  if (!has_map_) return;
  const bool aligned = master.geometry().sameGeometry(map_geometry_);
  auto combine = [this](uint8_t v, uint8_t& m) {
    if (!s_.use_maximum) m = v;
    else if (v != kNoInformation && (m == kNoInformation || v > m)) m = v;
  };
  for (int y = box.y0; y < box.y1; ++y) {
    uint8_t* out = &master.costs()[master.index(box.x0, y)];
    if (aligned) {  // the usual case: the master has the map's cells
      const uint8_t* in = &costs_[static_cast<size_t>(y) * map_geometry_.width + box.x0];
      if (!s_.use_maximum) std::copy_n(in, box.width(), out);
      else for (int i = 0; i < box.width(); ++i) combine(in[i], out[i]);
      continue;
    }
    for (int x = box.x0; x < box.x1; ++x) {  // another layer sized the master: look each centre up in the map
      const Eigen::Vector2i c = map_geometry_.cellOf(master.geometry().centreOf({x, y}));
      if (map_geometry_.inside(c.x(), c.y()))
        combine(costs_[static_cast<size_t>(c.y()) * map_geometry_.width + c.x()], out[x - box.x0]);
    }
  }
}

void StaticLayer::matchSize() {
  if (has_map_) markChanged({0, 0, map_geometry_.width, map_geometry_.height});
}

void StaticLayer::reset() {
  if (has_map_) markChanged({0, 0, map_geometry_.width, map_geometry_.height});
}

}  // namespace costmap
}  // namespace fleet_mapping
