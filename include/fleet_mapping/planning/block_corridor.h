#pragma once
// Where a far plan may go: the search grid in blocks of 4 x 4 cells, a block kept when its free cells are one
// piece, blocks joined where a free cell of one touches a free cell of the next (so a route over blocks is a path
// over cells); the least-cost route from the goal's block to the start's (dearer through blocks with fewer free
// cells), and a corridor of blocks round it. The wavefront searches the corridor first (most of a map is never
// looked at), the whole grid when there is no route or the corridor holds no path. Kept current box by box.
#include <cstdint>
#include <vector>

#include "fleet_mapping/costmap/costmap.h"
#include "fleet_mapping/planning/search_grid.h"

namespace fleet_mapping {
namespace planning {

class BlockCorridor {
 public:
  static constexpr int kShift = 2;  // blocks of 1 << kShift cells a side

  void rebuild(const SearchGrid& g);
  void update(const SearchGrid& g, const costmap::CellBox& box);  // cells of box changed in g
  // The route between the blocks of cells s and g and the blocks within radius_cells of it (Chebyshev);
  // false when no route joins them (then nothing is allowed).
  bool solve(int sx, int sy, int gx, int gy, int radius_cells);
  void openAll();  // every block: for the search that must not miss a path

  // Per block (index()): nonzero where the search may go.
  const uint8_t* allowed() const { return allowed_.data(); }
  int index(int bx, int by) const { return (by + 1) * stride_ + bx + 1; }
  int stride() const { return stride_; }
  bool allowedAt(int x, int y) const { return allowed_[index(x >> kShift, y >> kShift)] != 0; }
  size_t allowedCount() const;

 private:
  void refresh(const SearchGrid& g, int bx, int by);
  // Least-cost route from block `from` until block `to` is settled; false when it never is.
  bool route(int32_t from, int32_t to);
  void widen(int32_t to, int radius_blocks);  // allows the route ending at `to` and its surroundings

  int width_ = 0, height_ = 0, stride_ = 0;  // in blocks; one impassable block of padding round them
  std::vector<uint8_t> free_;                // free cells per block, 0..16
  std::vector<uint8_t> exits_;               // per block, bit k: a step to the neighbour in direction k
  std::vector<uint8_t> allowed_;
  std::vector<int32_t> cost_, parent_;
  std::vector<uint32_t> stamp_;  // cost_ and parent_ are this route's where stamp_ == generation_
  uint32_t generation_ = 0;
  std::vector<std::vector<int32_t>> buckets_;
  std::vector<int32_t> queue_;
};

}  // namespace planning
}  // namespace fleet_mapping
