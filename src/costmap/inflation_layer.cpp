#include "fleet_mapping/costmap/inflation_layer.h"

#include <algorithm>
#include <cmath>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/costmap/distance_field.h"
#include "fleet_mapping/costmap/layered_costmap.h"

namespace fleet_mapping {
namespace costmap {
namespace {

const CostSet kLethalSources = costSet({kLethal});  // what inflation measures from

}  // namespace

void InflationSettings::validate() const {
  require(std::isfinite(inflation_radius) && inflation_radius >= 0.0, "inflation_radius", "must be >= 0 m");
  require(std::isfinite(cost_scaling_factor) && cost_scaling_factor >= 0.0, "cost_scaling_factor", "must be >= 0");
  require(!(inflate_unknown && keep_unknown), "keep_unknown", "cannot be set with inflate_unknown");
}

InflationLayer::InflationLayer(const InflationSettings& s) : s_(s) { s_.validate(); }

void InflationLayer::setSettings(const InflationSettings& s) {
  s.validate();
  s_ = s;
  computeKernel();
  need_reinflation_ = true;
}

uint8_t InflationLayer::computeCost(double d) const {
  if (d == 0.0) return kLethal;
  const double metres = d * resolution_;
  if (metres <= inscribed_) return kInscribed;
  const double factor = std::exp(-s_.cost_scaling_factor * (metres - inscribed_));
  return static_cast<uint8_t>((kInscribed - 1) * factor);
}

void InflationLayer::setInscribedRadius(double metres) {
  inscribed_ = metres;
  computeKernel();
  need_reinflation_ = true;
}

void InflationLayer::computeKernel() {
  if (!(resolution_ > 0.0)) return;
  cell_radius_ = static_cast<int>(std::max(0.0, std::ceil(s_.inflation_radius / resolution_)));
  const int n = (cell_radius_ + 1) * (cell_radius_ + 1) + 1;
  kernel_.assign(static_cast<size_t>(n), 0);
  for (int d2 = 0; d2 < n; ++d2) {
    const double d = std::sqrt(static_cast<double>(d2));
    kernel_[static_cast<size_t>(d2)] = d <= cell_radius_ ? computeCost(d) : 0;
  }
}

void InflationLayer::matchSize() {
  resolution_ = parent_->costmap().resolution();
  computeKernel();
  need_reinflation_ = true;
}

void InflationLayer::onFootprintChanged() {
  inscribed_ = parent_->inscribedRadius();
  computeKernel();
  need_reinflation_ = true;
}

void InflationLayer::updateBounds(double, double, double, Bounds& bounds) {
  if (need_reinflation_) {
    bounds = Bounds::everything();
    need_reinflation_ = false;
  } else if (!bounds.empty()) {  // cells this far from a change may see their nearest obstacle change
    bounds.include(bounds.min_x - s_.inflation_radius, bounds.min_y - s_.inflation_radius);
    bounds.include(bounds.max_x + s_.inflation_radius, bounds.max_y + s_.inflation_radius);
  }
}

void InflationLayer::updateCosts(Costmap& master, const CellBox& box) {
  if (cell_radius_ == 0 || kernel_.empty() || box.empty()) return;
  const CellBox all = master.all();
  const bool whole = 2 * static_cast<size_t>(box.width()) * box.height() >= static_cast<size_t>(all.width()) * all.height();
  if (!field_valid_ || field_.box.x1 != all.x1 || field_.box.y1 != all.y1 || whole) measureAll(master);
  else measureChanges(master, box);
  writeCosts(master, box);
}

void InflationLayer::measureAll(const Costmap& master) {
  distanceField(master, master.all(), kLethalSources, cell_radius_ + 1, 0, field_);
  field_valid_ = true;
}

// The box's cells that became lethal are folded in; around those that stopped being lethal, measured again.
// (A cell was lethal when its distance is 0: the field itself remembers.)
void InflationLayer::measureChanges(const Costmap& master, const CellBox& box) {
  CellBox removed{box.x1, box.y1, box.x0, box.y0}, added = removed;
  added_cells_.clear();
  for (int y = box.y0; y < box.y1; ++y) {
    const uint8_t* now = &master.costs()[master.index(box.x0, y)];
    const int32_t* d2 = &field_.d2[master.index(box.x0, y)];  // 0 exactly where it was lethal
    bool differs = false;  // most rows did not change: a loop that vectorises says so
    for (int x = 0; x < box.width(); ++x) differs |= (now[x] == kLethal) != (d2[x] == 0);
    if (!differs) continue;
    for (int x = 0; x < box.width(); ++x) {
      const bool l = now[x] == kLethal;
      if (l == (d2[x] == 0)) continue;
      CellBox& b = l ? added : removed;
      b.x0 = std::min(b.x0, box.x0 + x), b.x1 = std::max(b.x1, box.x0 + x + 1);
      b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y + 1);
      if (l) added_cells_.emplace_back(box.x0 + x, y);
    }
  }
  const int r = cell_radius_ + 1;
  if (!removed.empty()) {  // every cell that may have had a removed one as its nearest, from all sources
    distanceField(master, removed.grown(r).clipped(master.width(), master.height()), kLethalSources, r, r, part_);
    for (int y = part_.box.y0; y < part_.box.y1; ++y)
      std::copy_n(&part_.d2[static_cast<size_t>(y - part_.box.y0) * part_.box.width()], part_.box.width(),
                  &field_.d2[master.index(part_.box.x0, y)]);
  }
  if (!added.empty()) foldInAdded(added.grown(r).clipped(master.width(), master.height()));
}

// The added cells alone, measured over `near` (their box grown by the radius), folded in by minimum.
void InflationLayer::foldInAdded(const CellBox& near) {
  const int w = field_.box.width();
  sparseDistanceField(added_cells_, near, cell_radius_ + 1, part_);
  for (int y = near.y0; y < near.y1; ++y) {
    const int32_t* in = &part_.d2[static_cast<size_t>(y - near.y0) * near.width()];
    int32_t* out = &field_.d2[static_cast<size_t>(y) * w + near.x0];
    for (int x = 0; x < near.width(); ++x) out[x] = std::min(out[x], in[x]);
  }
}

void InflationLayer::writeCosts(Costmap& master, const CellBox& box) const {
  // The kernel's last entry is 0: farther cells clamp onto it. Unknown cells take a cost from threshold up (the
  // kernel never reaches kNoInformation: kept, they take none).
  const int32_t last = static_cast<int32_t>(kernel_.size()) - 1;
  const uint8_t threshold = s_.keep_unknown ? kNoInformation : s_.inflate_unknown ? 1 : kInscribed;
  const uint8_t* kernel = kernel_.data();  // locals: the byte stores below could alias members
  const int w = box.width();
  for (int y = box.y0; y < box.y1; ++y) {
    const int32_t* d2 = &field_.d2[master.index(box.x0, y)];
    uint8_t* out = &master.costs()[master.index(box.x0, y)];
    for (int i = 0; i < w; ++i) {  // branch-free: most cells are near something in a building
      const uint8_t cost = kernel[std::min(d2[i], last)], m = out[i];
      const uint8_t known = std::max(m, cost), unknown = cost >= threshold ? cost : m;
      out[i] = m == kNoInformation ? unknown : known;
    }
  }
}

}  // namespace costmap
}  // namespace fleet_mapping
