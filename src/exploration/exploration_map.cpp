#include "fleet_mapping/exploration/exploration_map.h"

#include <algorithm>
#include <cmath>

#include "fleet_mapping/common/grid_disc.h"
#include "fleet_mapping/exploration/frontier.h"

namespace fleet_mapping {
namespace exploration {

OccupancyGridData coarsened(const OccupancyGridData& g, double resolution) {
  const int k = static_cast<int>(std::lround(resolution / g.resolution));
  if (k <= 1) return g;
  OccupancyGridData out;
  static_cast<GridGeometry&>(out) = g;
  out.width = (g.width + k - 1) / k, out.height = (g.height + k - 1) / k, out.resolution = g.resolution * k;
  out.data.assign(out.cells(), -1);
  for (int cy = 0; cy < out.height; ++cy)
    for (int cx = 0; cx < out.width; ++cx) {
      int free = 0, cells = 0;
      bool occupied = false;
      for (int y = cy * k; y < std::min(g.height, (cy + 1) * k); ++y)
        for (int x = cx * k; x < std::min(g.width, (cx + 1) * k); ++x, ++cells) {
          occupied = occupied || isOccupied(g.at(x, y));
          free += isFree(g.at(x, y));
        }
      out.data[static_cast<size_t>(cy) * out.width + cx] = occupied ? 100 : 2 * free >= cells ? 0 : -1;
    }
  return out;
}

ExplorationMap::ExplorationMap(double resolution, double footprint_radius, double trail_step)
    : resolution_(resolution), radius_(footprint_radius), step_(trail_step) {}

const OccupancyGridData& ExplorationMap::update(const OccupancyGridData& g, const std::vector<Eigen::Vector2d>& robots) {
  map_ = resolution_ > 0.0 ? coarsened(g, resolution_) : g;
  if (radius_ <= 0.0) return map_;
  for (const Eigen::Vector2d& p : robots)
    if (std::none_of(trail_.begin(), trail_.end(), [&](const Eigen::Vector2d& t) { return (t - p).norm() < step_; }))
      trail_.push_back(p);
  growToHold(trail_, radius_ + map_.resolution);
  markTrail();
  return map_;
}

// A larger grid (unknown around the old one) when a point's disc of margin falls outside.
void ExplorationMap::growToHold(const std::vector<Eigen::Vector2d>& points, double margin) {
  if (points.empty() || map_.width <= 0) return;
  const int n = static_cast<int>(std::ceil(margin / map_.resolution));
  int x0 = 0, y0 = 0, x1 = map_.width, y1 = map_.height;
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2i c = map_.cellOf(p);
    x0 = std::min(x0, c.x() - n), y0 = std::min(y0, c.y() - n);
    x1 = std::max(x1, c.x() + n + 1), y1 = std::max(y1, c.y() + n + 1);
  }
  if (x0 == 0 && y0 == 0 && x1 == map_.width && y1 == map_.height) return;
  OccupancyGridData out;
  static_cast<GridGeometry&>(out) = map_;
  out.width = x1 - x0, out.height = y1 - y0;
  out.origin = map_.fromGrid(map_.resolution * Eigen::Vector2d(x0, y0));
  out.data.assign(out.cells(), -1);
  for (int y = 0; y < map_.height; ++y)
    std::copy_n(&map_.data[static_cast<size_t>(y) * map_.width], map_.width,
                &out.data[static_cast<size_t>(y - y0) * out.width - x0]);
  map_ = std::move(out);
}

// Unknown cells under any robot's footprint, wherever it has stood, are free.
void ExplorationMap::markTrail() {
  for (const Eigen::Vector2d& at : trail_)
    forEachCellWithin(map_, at, radius_, [this](int x, int y) {
      int8_t& v = map_.data[static_cast<size_t>(y) * map_.width + x];
      if (isUnknown(v)) v = 0;
    });
}

}  // namespace exploration
}  // namespace fleet_mapping
