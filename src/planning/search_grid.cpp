#include "fleet_mapping/planning/search_grid.h"

#include <algorithm>
#include <cmath>

#include "fleet_mapping/costmap/distance_field.h"

namespace fleet_mapping {
namespace planning {

namespace fc = costmap;

namespace {

// Step surcharge by costmap cost: inflation costs scaled to 0..clearance_cost; unknown passable at no
// extra cost here (the footprint rule below charges it) or blocked.
std::array<uint8_t, 256> translation(const PlannerSettings& s) {
  std::array<uint8_t, 256> t{};
  for (int c = 0; c < 256; ++c)
    t[c] = c == fc::kNoInformation ? (s.unknown_traversable ? 0 : SearchGrid::kBlocked)
         : c >= fc::kInscribed ? SearchGrid::kBlocked
                               : static_cast<uint8_t>((c * s.clearance_cost + 126) / 252);
  return t;
}

}  // namespace

void SearchGrid::rebuild(const fc::Costmap& c, const PlannerSettings& s) {
  g_ = c.geometry();
  cost_.assign(static_cast<size_t>(stride()) * (g_.height + 2), kBlocked);
  update(c, s, c.all());
}

void SearchGrid::update(const fc::Costmap& c, const PlannerSettings& s, const fc::CellBox& changed) {
  const fc::CellBox box = changed.clipped(g_.width, g_.height);
  if (box.empty()) return;
  const std::array<uint8_t, 256> t = translation(s);
  for (int y = box.y0; y < box.y1; ++y) {
    const uint8_t* in = &c.costs()[c.index(box.x0, y)];
    uint8_t* out = &cost_[index(box.x0, y)];
    for (int i = 0; i < box.width(); ++i) out[i] = t[in[i]];
  }
  // The footprint would stand partly in space nobody has seen: dearer, so paths keep to known ground; or, with
  // unknown space not traversable, blocked (the whole footprint stays where the cameras have seen free space).
  static const fc::CostSet unknown = fc::costSet({fc::kNoInformation});
  const int r = static_cast<int>(std::ceil(s.robot_radius / g_.resolution));
  const bool rule = s.unknown_traversable ? s.unknown_cost > 0 : s.unknownClearance() > 0.0;
  if (!rule || !fc::anyCost(c, box.grown(r), unknown)) return;
  const fc::DistanceField near = fc::distanceField(c, box, unknown, r + 1, r + 1);
  const double radius = (s.unknown_traversable ? s.robot_radius : s.unknownClearance()) / g_.resolution;
  const int32_t radius2 = static_cast<int32_t>(std::ceil(radius * radius));  // d < radius <=> d2 < radius2
  for (int y = box.y0; y < box.y1; ++y) {
    uint8_t* out = &cost_[index(box.x0, y)];
    for (int x = box.x0; x < box.x1; ++x)
      if (near.squared(x, y) < radius2 && !blocked(out[x - box.x0]))
        out[x - box.x0] = s.unknown_traversable ? static_cast<uint8_t>(out[x - box.x0] + s.unknown_cost) : kBlocked;
  }
}

std::vector<std::pair<int, uint8_t>> SearchGrid::openEscape(const fc::Costmap& c, const PlannerSettings& s, int gx,
                                                            int gy, uint8_t surcharge) {
  std::vector<std::pair<int, uint8_t>> changed;
  // Blocked but not an obstacle: in the inscribed zone, or (unknown not traversable) near unseen space.
  auto escapable = [&](int x, int y) {
    const uint8_t v = c.cost(x, y);
    return v == fc::kInscribed || (!s.unknown_traversable && v < fc::kInscribed);
  };
  if (!contains(gx, gy) || !blocked(cost(gx, gy)) || !escapable(gx, gy)) return changed;
  // Exact distances to obstacles around the start (escape is rare: computed here, not kept).
  const int reach = 3 * (static_cast<int>(std::ceil(s.robot_radius / g_.resolution)) + 2);
  const fc::CostSet obstacles =
      s.unknown_traversable ? fc::costSet({fc::kLethal}) : fc::costSet({fc::kLethal, fc::kNoInformation});
  const fc::CellBox area = fc::CellBox{gx, gy, gx + 1, gy + 1}.grown(2 * reach).clipped(g_.width, g_.height);
  const fc::DistanceField dist = fc::distanceField(c, area, obstacles);
  const fc::CellBox inner = area.grown(-reach);  // distances here see every obstacle that matters
  auto open = [&](int x, int y) {
    changed.emplace_back(index(x, y), cost(x, y));
    cost_[index(x, y)] = surcharge;
  };
  static const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  std::vector<Eigen::Vector2i> stack{{gx, gy}};
  open(gx, gy);
  while (!stack.empty()) {
    const Eigen::Vector2i q = stack.back();
    stack.pop_back();
    for (int k = 0; k < 8; ++k) {
      const int x = q.x() + dx[k], y = q.y() + dy[k];
      if (!inner.contains(x, y) || !blocked(cost(x, y)) || !escapable(x, y)) continue;
      if (dist.squared(x, y) <= dist.squared(q.x(), q.y())) continue;
      open(x, y);
      stack.emplace_back(x, y);
    }
  }
  return changed;
}

void SearchGrid::restore(const std::vector<std::pair<int, uint8_t>>& changed) {
  for (auto it = changed.rbegin(); it != changed.rend(); ++it) cost_[it->first] = it->second;
}

}  // namespace planning
}  // namespace fleet_mapping
