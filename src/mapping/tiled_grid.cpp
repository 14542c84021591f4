#include "fleet_mapping/mapping/tiled_grid.h"

#include <algorithm>
#include <climits>
#include <cmath>

namespace fleet_mapping {
namespace mapping {

TiledGrid::TiledGrid(double resolution) : resolution_(resolution) {}

int TiledGrid::cellOf(double metres) const { return static_cast<int>(std::floor(metres / resolution_)); }

TiledGrid::Tile* TiledGrid::tile(int ix, int iy, bool create) {
  const uint64_t k = key(ix >> kTileBits, iy >> kTileBits);
  if (last_tile_ && k == last_key_) return last_tile_;  // (tile -1,-1 has the initial key)
  auto it = tiles_.find(k);
  if (it == tiles_.end()) {
    if (!create) return nullptr;
    auto t = std::make_unique<Tile>();
    t->fill(kUnknown);
    it = tiles_.emplace(k, std::move(t)).first;
  }
  last_key_ = k;
  last_tile_ = it->second.get();
  return last_tile_;
}

const TiledGrid::Tile* TiledGrid::tile(int ix, int iy) const {
  const auto it = tiles_.find(key(ix >> kTileBits, iy >> kTileBits));
  return it == tiles_.end() ? nullptr : it->second.get();
}

namespace {
inline size_t within(int ix, int iy) {
  return static_cast<size_t>(iy & (TiledGrid::kTileSize - 1)) * TiledGrid::kTileSize + (ix & (TiledGrid::kTileSize - 1));
}
}  // namespace

void TiledGrid::update(int ix, int iy, int delta, int lo, int hi) {
  int8_t& c = (*tile(ix, iy, true))[within(ix, iy)];
  const int v = (c == kUnknown ? 0 : c) + delta;
  c = static_cast<int8_t>(std::max(lo, std::min(hi, v)));
}

int8_t TiledGrid::value(int ix, int iy) const {
  const Tile* t = tile(ix, iy);
  return t ? (*t)[within(ix, iy)] : kUnknown;
}

void TiledGrid::readWindow(int x0, int y0, int w, int h, int8_t* out) const {
  std::fill(out, out + static_cast<size_t>(w) * h, kUnknown);
  for (int ty = y0 >> kTileBits; ty <= (y0 + h - 1) >> kTileBits; ++ty)
    for (int tx = x0 >> kTileBits; tx <= (x0 + w - 1) >> kTileBits; ++tx) {
      const auto it = tiles_.find(key(tx, ty));
      if (it == tiles_.end()) continue;
      // The tile's cells inside the window, row by row.
      const int cx0 = std::max(x0, tx << kTileBits), cx1 = std::min(x0 + w, (tx + 1) << kTileBits);
      const int cy0 = std::max(y0, ty << kTileBits), cy1 = std::min(y0 + h, (ty + 1) << kTileBits);
      for (int y = cy0; y < cy1; ++y)
        std::copy_n(it->second->data() + within(cx0, y), cx1 - cx0, out + static_cast<size_t>(y - y0) * w + (cx0 - x0));
    }
}

void TiledGrid::set(int ix, int iy, int8_t v) { (*tile(ix, iy, true))[within(ix, iy)] = v; }

size_t TiledGrid::memoryBytes() const {
  const size_t per_tile = sizeof(Tile) + sizeof(std::unique_ptr<Tile>) + sizeof(uint64_t) + 2 * sizeof(void*);
  return tiles_.size() * per_tile + tiles_.bucket_count() * sizeof(void*);
}

bool TiledGrid::bounds(int& min_x, int& min_y, int& max_x, int& max_y) const {
  if (tiles_.empty()) return false;
  min_x = min_y = INT_MAX;
  max_x = max_y = INT_MIN;
  for (const auto& kv : tiles_) {
    const int tx = static_cast<int32_t>(kv.first >> 32), ty = static_cast<int32_t>(kv.first & 0xffffffffu);
    min_x = std::min(min_x, tx * kTileSize);
    min_y = std::min(min_y, ty * kTileSize);
    max_x = std::max(max_x, (tx + 1) * kTileSize);
    max_y = std::max(max_y, (ty + 1) * kTileSize);
  }
  return true;
}

CellBox TiledGrid::bounds() const {
  CellBox b;
  if (!bounds(b.x0, b.y0, b.x1, b.y1)) return {};
  return b;
}

OccupancyGridData TiledGrid::toOccupancy(double free_threshold, double occupied_threshold, const CellBox* canvas) const {
  // One lookup per int8 value: log-odds -> 0..100.
  std::array<int8_t, 256> lut;
  for (int v = -128; v < 128; ++v) {
    const double p = 1.0 - 1.0 / (1.0 + std::exp(v / kScale));
    int8_t out = static_cast<int8_t>(std::lround(100.0 * p));
    if (p >= occupied_threshold) out = 100;
    if (p <= free_threshold) out = 0;
    lut[v + 128] = v == kUnknown ? -1 : out;
  }
  OccupancyGridData g;
  g.resolution = resolution_;
  int x0, y0, x1, y1;
  if (!bounds(x0, y0, x1, y1)) return g;
  if (canvas && !canvas->empty()) x0 = canvas->x0, y0 = canvas->y0, x1 = canvas->x1, y1 = canvas->y1;
  g.width = x1 - x0;
  g.height = y1 - y0;
  g.origin = Eigen::Vector2d(x0 * resolution_, y0 * resolution_);
  g.data.assign(static_cast<size_t>(g.width) * g.height, -1);
  for (const auto& kv : tiles_) {
    const int tx = static_cast<int32_t>(kv.first >> 32) * kTileSize - x0;
    const int ty = static_cast<int32_t>(kv.first & 0xffffffffu) * kTileSize - y0;
    const Tile& t = *kv.second;
    const int c0 = std::max(0, -tx), c1 = std::min(kTileSize, g.width - tx);  // a canvas may cut a tile
    for (int r = std::max(0, -ty); r < std::min(kTileSize, g.height - ty); ++r) {
      int8_t* row = &g.data[static_cast<size_t>(ty + r) * g.width + tx];
      for (int c = c0; c < c1; ++c) row[c] = lut[t[r * kTileSize + c] + 128];
    }
  }
  return g;
}

void TiledGrid::fromOccupancy(const OccupancyGridData& g, int lo, int hi) {
  clear();
  resolution_ = g.resolution;
  const int ox = cellOf(g.origin.x() + 0.5 * resolution_), oy = cellOf(g.origin.y() + 0.5 * resolution_);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const int8_t v = g.at(x, y);
      if (v < 0) continue;
      const double p = std::min(0.99, std::max(0.01, v / 100.0));
      const int steps = static_cast<int>(std::lround(std::log(p / (1.0 - p)) * kScale));
      set(ox + x, oy + y, static_cast<int8_t>(std::max(lo, std::min(hi, steps))));
    }
  }
}

}  // namespace mapping
}  // namespace fleet_mapping
