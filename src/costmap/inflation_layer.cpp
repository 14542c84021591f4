#include "fleet_mapping/costmap/inflation_layer.h"

#include <algorithm>
#include <cmath>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/costmap/distance_field.h"
#include "fleet_mapping/costmap/layered_costmap.h"

namespace fleet_mapping {
namespace costmap {

void InflationSettings::validate() const {
  require(std::isfinite(inflation_radius) && inflation_radius >= 0.0, "inflation_radius", "must be >= 0 m");
  require(std::isfinite(cost_scaling_factor) && cost_scaling_factor >= 0.0, "cost_scaling_factor", "must be >= 0");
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
  // Obstacles up to the radius outside the box still reach into it: take them as sources too.
  static const CostSet lethal = costSet({kLethal});
  distanceField(master, box, lethal, cell_radius_ + 1, cell_radius_ + 1, dist_);
  const DistanceField& dist = dist_;
  // The kernel's last entry is 0: farther cells clamp onto it. Unknown cells take a cost from threshold up.
  const int32_t last = static_cast<int32_t>(kernel_.size()) - 1;
  const uint8_t threshold = s_.inflate_unknown ? 1 : kInscribed;
  const uint8_t* kernel = kernel_.data();  // locals: the byte stores below could alias members
  const int w = box.width();
  for (int y = box.y0; y < box.y1; ++y) {
    const int32_t* d2 = &dist.d2[static_cast<size_t>(y - dist.box.y0) * dist.box.width()];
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
