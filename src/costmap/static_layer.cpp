#include "fleet_mapping/costmap/static_layer.h"

#include <algorithm>

#include "fleet_mapping/common/map_changes.h"
#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/costmap/layered_costmap.h"

namespace fleet_mapping {
namespace costmap {

void StaticLayerSettings::validate() const {
  require(lethal_cost_threshold >= 1 && lethal_cost_threshold <= 100, "lethal_cost_threshold", "must be 1..100");
  require(unknown_cost_value >= -1 && unknown_cost_value <= 100, "unknown_cost_value", "must be -1..100");
}

StaticLayer::StaticLayer(const StaticLayerSettings& s) : s_(s) {
  s_.validate();
  buildTable();
}

void StaticLayer::setSettings(const StaticLayerSettings& s) {
  s.validate();
  s_ = s;
  buildTable();
  if (!has_map_) return;
  interpretInto(map_.data.data(), allCells());
  markAll();
}

// costmap_2d's StaticLayer::interpretValue, for every occupancy value once.
void StaticLayer::buildTable() {
  for (int v = -128; v < 128; ++v) table_[static_cast<uint8_t>(v)] = interpretValue(static_cast<int8_t>(v));
}

uint8_t StaticLayer::interpretValue(int8_t v) const {
  if (v == s_.unknown_cost_value) return s_.track_unknown_space ? kNoInformation : kFreeSpace;
  if (v < 0) return s_.track_unknown_space ? kNoInformation : kFreeSpace;  // any other negative value
  if (v >= s_.lethal_cost_threshold) return kLethal;
  if (s_.trinary_costmap) return kFreeSpace;
  return static_cast<uint8_t>(static_cast<double>(v) / s_.lethal_cost_threshold * kLethal);
}

void StaticLayer::setMap(const OccupancyGridData& map) {
  const bool same_cells = has_map_ && map_.sameGeometry(map);
  map_ = map;
  costs_.resize(map_.data.size());
  const CellBox changed = interpretInto(map_.data.data(), allCells());
  has_map_ = true;
  if (parent_ && !parent_->costmap().geometry().sameGeometry(map_)) parent_->resizeMap(map_);
  // The same cells again (a map republished): only what changed is rewritten.
  if (same_cells) markChanged(changed);
  else markAll();
}

bool StaticLayer::applyUpdate(const GridPatch& patch, std::string& why) {
  if (!has_map_) return why = "an update before any map", false;
  if (!applyPatch(map_, patch, why)) return false;
  markChanged(interpretInto(patch.data.data(), patch.box()));
  return true;
}

// Costs for the cells of box (src: box.width() values per row); returns the cells whose cost changed.
CellBox StaticLayer::interpretInto(const int8_t* src, const CellBox& box) {
  CellBox changed;
  for (int r = 0; r < box.height(); ++r) {
    const int8_t* in = src + static_cast<size_t>(r) * box.width();
    uint8_t* out = &costs_[static_cast<size_t>(box.y0 + r) * map_.width + box.x0];
    int first = -1, last = -1;
    for (int c = 0; c < box.width(); ++c) {
      const uint8_t v = interpret(in[c]);
      if (v == out[c]) continue;
      out[c] = v, last = c;
      if (first < 0) first = c;
    }
    if (first >= 0) changed = changed.united({box.x0 + first, box.y0 + r, box.x0 + last + 1, box.y0 + r + 1});
  }
  return changed;
}

void StaticLayer::markChanged(const CellBox& box) { changed_ = changed_.united(box); }
void StaticLayer::markAll() { markChanged(allCells()); }

void StaticLayer::updateBounds(double, double, double, Bounds& bounds) {
  if (!has_map_ || changed_.empty()) return;
  const double r = map_.resolution;
  // The changed cells' corners in the map frame (the grid may be rotated).
  for (int cx : {changed_.x0, changed_.x1})
    for (int cy : {changed_.y0, changed_.y1}) {
      const Eigen::Vector2d p = map_.fromGrid(r * Eigen::Vector2d(cx, cy));
      bounds.include(p.x(), p.y());
    }
  changed_ = {};
}

void StaticLayer::updateCosts(Costmap& master, const CellBox& box) {
  if (!has_map_) return;
  const bool aligned = master.geometry().sameGeometry(map_);
  auto combine = [this](uint8_t v, uint8_t& m) {
    if (!s_.use_maximum) m = v;
    else if (v != kNoInformation && (m == kNoInformation || v > m)) m = v;
  };
  for (int y = box.y0; y < box.y1; ++y) {
    uint8_t* out = &master.costs()[master.index(box.x0, y)];
    if (aligned) {  // the usual case: the master has the map's cells
      const uint8_t* in = &costs_[static_cast<size_t>(y) * map_.width + box.x0];
      if (!s_.use_maximum) std::copy_n(in, box.width(), out);
      else for (int i = 0; i < box.width(); ++i) combine(in[i], out[i]);
      continue;
    }
    for (int x = box.x0; x < box.x1; ++x) {  // another layer sized the master: look each centre up in the map
      const Eigen::Vector2i c = map_.cellOf(master.geometry().centreOf({x, y}));
      if (map_.inside(c.x(), c.y()))
        combine(costs_[static_cast<size_t>(c.y()) * map_.width + c.x()], out[x - box.x0]);
    }
  }
}

void StaticLayer::matchSize() {
  if (has_map_) markAll();
}

void StaticLayer::reset() {
  if (has_map_) markAll();
}

}  // namespace costmap
}  // namespace fleet_mapping
