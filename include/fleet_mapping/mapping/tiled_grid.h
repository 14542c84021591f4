#pragma once
// A log-odds occupancy grid that grows in 64 x 64-cell tiles as the robot explores: memory follows the
// explored area, not a fixed canvas. Cells are int8 log-odds (1/32 per step); -128 means unknown.
// Cell (ix, iy) covers [ix, ix+1) x [iy, iy+1) times resolution, map frame.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "fleet_mapping/common/grid_patch.h"
#include "fleet_mapping/common/occupancy_grid.h"

namespace fleet_mapping {
namespace mapping {

class TiledGrid {
 public:
  static constexpr int kTileBits = 6;
  static constexpr int kTileSize = 1 << kTileBits;  // cells per tile side
  static constexpr int8_t kUnknown = -128;
  static constexpr float kScale = 32.0f;  // int8 steps per unit of log-odds

  explicit TiledGrid(double resolution);

  double resolution() const { return resolution_; }
  int cellOf(double metres) const;  // floor(metres / resolution)

  // Adds delta (int8 steps) to a cell, creating its tile; clamps to [lo, hi]. Unknown cells start at 0.
  void update(int ix, int iy, int delta, int lo, int hi);
  int8_t value(int ix, int iy) const;  // kUnknown when never observed
  // Cells [x0, x0 + w) x [y0, y0 + h) into out (w * h, row y0 first), kUnknown where never observed.
  void readWindow(int x0, int y0, int w, int h, int8_t* out) const;
  void set(int ix, int iy, int8_t v);
  void clear() { tiles_.clear(); last_key_ = ~0ULL; last_tile_ = nullptr; }

  size_t tileCount() const { return tiles_.size(); }
  size_t memoryBytes() const;  // tiles plus the index that finds them
  // Cell bounds of all tiles [min, max) ; false when empty.
  bool bounds(int& min_x, int& min_y, int& max_x, int& max_y) const;

  // 0..100 / -1 over the tiles' bounds; probability above occupied -> 100, below free -> 0, between scaled.
  // Over canvas instead (absolute cells) when one is given: cells outside the tiles are unknown, tiles outside
  // the canvas are left out.
  OccupancyGridData toOccupancy(double free_threshold, double occupied_threshold, const CellBox* canvas = nullptr) const;
  CellBox bounds() const;  // empty when there are no tiles
  // Back from an exported grid (a saved map): 100 -> lo-odds max, 0 -> min, -1 unknown, between by probability.
  void fromOccupancy(const OccupancyGridData& grid, int lo, int hi);

 private:
  using Tile = std::array<int8_t, kTileSize * kTileSize>;
  static uint64_t key(int tx, int ty) {
    return (static_cast<uint64_t>(static_cast<uint32_t>(tx)) << 32) | static_cast<uint32_t>(ty);
  }
  Tile* tile(int ix, int iy, bool create);
  const Tile* tile(int ix, int iy) const;

  double resolution_;
  std::unordered_map<uint64_t, std::unique_ptr<Tile>> tiles_;
  uint64_t last_key_ = ~0ULL;
  Tile* last_tile_ = nullptr;
};

}  // namespace mapping
}  // namespace fleet_mapping
