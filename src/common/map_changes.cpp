#include "fleet_mapping/common/map_changes.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace fleet_mapping {

size_t MapDelta::cells() const {
  size_t n = 0;
  for (const GridPatch& p : patches) n += p.data.size();
  return n;
}

bool applyPatch(OccupancyGridData& g, const GridPatch& p, std::string& why) {
  why = p.problemFor(g.width, g.height);
  if (!why.empty()) return false;
  for (int r = 0; r < p.height; ++r)
    std::copy_n(&p.data[static_cast<size_t>(r) * p.width], p.width, &g.data[static_cast<size_t>(p.y + r) * g.width + p.x]);
  return true;
}

MapChanges::MapChanges(int tile, int max_patches) : tile_(tile), max_patches_(max_patches) {
  if (tile < 1) throw std::invalid_argument("MapChanges: tile must be >= 1 cell");
  if (max_patches < 1) throw std::invalid_argument("MapChanges: max_patches must be >= 1");
}

MapDelta MapChanges::take(const OccupancyGridData& now) {
  MapDelta d;
  d.whole = !have_ || !last_.sameGeometry(now);
  if (!d.whole)
    for (const CellBox& b : fewest(changedRuns(now))) d.patches.push_back(cut(now, b));
  last_ = now;
  have_ = true;
  return d;
}

// Runs of changed tiles along each tile row.
std::vector<CellBox> MapChanges::changedRuns(const OccupancyGridData& now) const {
  std::vector<CellBox> runs;
  const int tiles_x = (now.width + tile_ - 1) / tile_, tiles_y = (now.height + tile_ - 1) / tile_;
  for (int ty = 0; ty < tiles_y; ++ty)
    for (int tx = 0; tx < tiles_x; ++tx) {
      if (!tileDiffers(now, tx, ty)) continue;
      int end = tx + 1;
      while (end < tiles_x && tileDiffers(now, end, ty)) ++end;
      runs.push_back({tx * tile_, ty * tile_, std::min(now.width, end * tile_), std::min(now.height, (ty + 1) * tile_)});
      tx = end;
    }
  return runs;
}

// At most max_patches boxes: the pair whose union adds the fewest cells is merged until they fit (a reader's
// queue, costmap_2d's static layer keeps 10, must hold one publish).
std::vector<CellBox> MapChanges::fewest(std::vector<CellBox> boxes) const {
  auto area = [](const CellBox& b) { return static_cast<long long>(b.width()) * b.height(); };
  while (boxes.size() > static_cast<size_t>(max_patches_)) {
    size_t bi = 0, bj = 1;
    long long best = -1;
    for (size_t i = 0; i < boxes.size(); ++i)
      for (size_t j = i + 1; j < boxes.size(); ++j) {
        const long long added = area(boxes[i].united(boxes[j])) - area(boxes[i]) - area(boxes[j]);
        if (best < 0 || added < best) best = added, bi = i, bj = j;
      }
    boxes[bi] = boxes[bi].united(boxes[bj]);
    boxes.erase(boxes.begin() + static_cast<std::ptrdiff_t>(bj));
  }
  return boxes;
}

bool MapChanges::tileDiffers(const OccupancyGridData& now, int tx, int ty) const {
  const int x0 = tx * tile_, n = std::min(now.width, x0 + tile_) - x0;
  for (int y = ty * tile_; y < std::min(now.height, (ty + 1) * tile_); ++y) {
    const size_t at = static_cast<size_t>(y) * now.width + x0;
    if (std::memcmp(&now.data[at], &last_.data[at], static_cast<size_t>(n)) != 0) return true;
  }
  return false;
}

GridPatch MapChanges::cut(const OccupancyGridData& now, const CellBox& b) const {
  GridPatch p{b.x0, b.y0, b.width(), b.height(), {}};
  p.data.reserve(static_cast<size_t>(p.width) * p.height);
  for (int y = b.y0; y < b.y1; ++y) {
    const auto row = now.data.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(y) * now.width);
    p.data.insert(p.data.end(), row + b.x0, row + b.x1);
  }
  return p;
}

}  // namespace fleet_mapping
