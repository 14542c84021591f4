#include "fleet_mapping/mapping/grid_inserter.h"

#include <cmath>
#include <cstdlib>

namespace fleet_mapping {
namespace mapping {

GridInserter::GridInserter(const MapperSettings& s) : s_(s) {
  s_.validate();
  auto steps = [](double l) { return static_cast<int>(std::lround(l * TiledGrid::kScale)); };
  hit_ = steps(s_.log_odds_hit);
  miss_ = steps(s_.log_odds_miss);
  lo_ = steps(s_.log_odds_min);
  hi_ = steps(s_.log_odds_max);
  half_ = static_cast<int>(std::ceil(s_.max_range / s_.resolution)) + 2;
  side_ = 2 * half_ + 1;
  seen_.assign(static_cast<size_t>(side_) * side_, 0);
}

bool GridInserter::firstVisit(int ix, int iy) {
  const int lx = ix - cx_ + half_, ly = iy - cy_ + half_;
  if (lx < 0 || ly < 0 || lx >= side_ || ly >= side_) return true;  // outside the window: cannot repeat much
  uint32_t& s = seen_[static_cast<size_t>(ly) * side_ + lx];
  if (s == stamp_) return false;
  s = stamp_;
  return true;
}

// Bresenham from (x0, y0) towards (x1, y1), a miss in every cell not yet touched by this scan.
void GridInserter::clearRay(int x0, int y0, int x1, int y1, bool include_end, TiledGrid& grid, size_t& updated) {
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  for (;;) {
    const bool end = x0 == x1 && y0 == y1;
    if (end && !include_end) return;
    if (firstVisit(x0, y0)) {
      grid.update(x0, y0, miss_, lo_, hi_);
      ++updated;
    }
    if (end) return;
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, x0 += sx;
    if (e2 <= dx) err += dx, y0 += sy;
  }
}

size_t GridInserter::insert(const BandScan& scan, TiledGrid& grid) {
  if (++stamp_ == 0) {  // wrapped: forget old stamps
    std::fill(seen_.begin(), seen_.end(), 0);
    stamp_ = 1;
  }
  cx_ = grid.cellOf(scan.origin.x());
  cy_ = grid.cellOf(scan.origin.y());
  size_t updated = 0;
  auto cellOf = [&](const Eigen::Vector2d& p, int& ix, int& iy) {
    ix = grid.cellOf(p.x());
    iy = grid.cellOf(p.y());
  };
  // Hits first, so a cell both hit and passed through in one scan counts as hit.
  for (size_t b = 0; b < scan.hit.size(); ++b) {
    if (scan.hit[b] > s_.max_range) continue;
    int ix, iy;
    cellOf(scan.hit_xy[b].cast<double>(), ix, iy);
    if (firstVisit(ix, iy)) {
      grid.update(ix, iy, hit_, lo_, hi_);
      ++updated;
    }
  }
  for (size_t b = 0; b < scan.hit.size(); ++b) {
    const bool hit = scan.hit[b] <= s_.max_range;
    double r = hit ? scan.hit[b] : 0.0;
    if (!hit && std::isfinite(scan.hit[b])) r = s_.max_range;  // obstacle beyond range: free up to it
    if (!hit && s_.clear_along_floor) r = std::max(r, std::min<double>(scan.floor[b], s_.max_range));
    if (r <= 0.0) continue;
    int ix, iy;
    cellOf(hit ? scan.hit_xy[b].cast<double>() : scan.along(b, r), ix, iy);
    clearRay(cx_, cy_, ix, iy, !hit, grid, updated);
  }
  return updated;
}

}  // namespace mapping
}  // namespace fleet_mapping
