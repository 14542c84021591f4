#include "fleet_mapping/planning/block_corridor.h"

#include <algorithm>
#include <climits>
#include <cstdlib>

namespace fleet_mapping {
namespace planning {

namespace {

constexpr int kSide = 1 << BlockCorridor::kShift;
constexpr int kCells = kSide * kSide;
// The neighbours in route order: 4 straight, then 4 diagonal.
constexpr int kDx[8] = {1, -1, 0, 0, 1, -1, 1, -1}, kDy[8] = {0, 0, 1, -1, 1, 1, -1, -1};

// A step between blocks: 10 straight, 14 diagonal, plus up to 10 more into a block the fewer cells it has free
// (a narrow passage may not hold the robot's way through).
inline int32_t stepCost(int k, int free_cells) { return (k < 4 ? 10 : 14) + (10 * (kCells - free_cells)) / kCells; }

// The block and the ring of cells round it, free or not (outside the map: not).
struct Window {
  bool free[kSide + 2][kSide + 2];  // [row][column], row 0 and column 0 outside the block
  Window(const SearchGrid& g, int x0, int y0) {
    // A block wholly inside the map has its ring inside the grid or its one-cell padding: read directly.
    const bool inner = x0 + kSide <= g.width() && y0 + kSide <= g.height();
    const uint8_t* cost = g.costs().data();
    for (int r = 0; r < kSide + 2; ++r)
      for (int c = 0; c < kSide + 2; ++c) {
        const int x = x0 - 1 + c, y = y0 - 1 + r;
        free[r][c] = (inner || g.contains(x, y)) && !SearchGrid::blocked(cost[g.index(x, y)]);
      }
  }
};

// True when the block's free cells are one 4-connected piece (8-connected without corner cutting is the same).
bool oneComponent(const Window& w) {
  static_assert(kSide == 4, "a block is a 16-bit mask");
  uint32_t cells = 0;
  for (int r = 0; r < kSide; ++r)
    for (int c = 0; c < kSide; ++c) cells |= static_cast<uint32_t>(w.free[r + 1][c + 1]) << (4 * r + c);
  if (cells == 0) return true;
  constexpr uint32_t kNotFirstColumn = 0xEEEE, kNotLastColumn = 0x7777;
  uint32_t seen = cells & (~cells + 1), grown = 0;  // the lowest free cell
  while (grown != seen) {
    grown = seen;
    seen |= (((seen << 1) & kNotFirstColumn) | ((seen >> 1) & kNotLastColumn) | (seen << 4) | (seen >> 4)) & cells;
  }
  return seen == cells;
}

}  // namespace

void BlockCorridor::rebuild(const SearchGrid& g) {
  width_ = (g.width() + kSide - 1) >> kShift, height_ = (g.height() + kSide - 1) >> kShift;
  stride_ = width_ + 2;
  const size_t n = static_cast<size_t>(stride_) * (height_ + 2);
  free_.assign(n, 0), exits_.assign(n, 0), allowed_.assign(n, 0);
  cost_.assign(n, 0), parent_.assign(n, -1), stamp_.assign(n, 0);
  generation_ = 0;
  for (int by = 0; by < height_; ++by)
    for (int bx = 0; bx < width_; ++bx) refresh(g, bx, by);
}

void BlockCorridor::update(const SearchGrid& g, const costmap::CellBox& changed) {
  const costmap::CellBox box = changed.clipped(g.width(), g.height());
  if (box.empty()) return;
  // The neighbours' exits towards changed blocks change too.
  const int bx0 = std::max(0, (box.x0 >> kShift) - 1), bx1 = std::min(width_ - 1, ((box.x1 - 1) >> kShift) + 1);
  const int by0 = std::max(0, (box.y0 >> kShift) - 1), by1 = std::min(height_ - 1, ((box.y1 - 1) >> kShift) + 1);
  for (int by = by0; by <= by1; ++by)
    for (int bx = bx0; bx <= bx1; ++bx) refresh(g, bx, by);
}

// Free cells, and exit k where a free cell touches a free cell of the neighbour in direction k: straight, side by
// side across the border; diagonal, corner to corner with both cells beside them free (no corner cutting).
void BlockCorridor::refresh(const SearchGrid& g, int bx, int by) {
  const Window w(g, bx << kShift, by << kShift);
  int n = 0;
  uint8_t out = 0;
  for (int i = 1; i <= kSide; ++i) {
    for (int j = 1; j <= kSide; ++j) n += w.free[i][j];
    out |= (w.free[i][kSide] && w.free[i][kSide + 1]) << 0 | (w.free[i][1] && w.free[i][0]) << 1 |
           (w.free[kSide][i] && w.free[kSide + 1][i]) << 2 | (w.free[1][i] && w.free[0][i]) << 3;
  }
  for (int k = 4; k < 8; ++k) {
    const int c = kDx[k] > 0 ? kSide : 1, r = kDy[k] > 0 ? kSide : 1;  // the corner cell on that side
    const int nc = c + kDx[k], nr = r + kDy[k];
    if (w.free[r][c] && w.free[nr][nc] && w.free[r][nc] && w.free[nr][c]) out |= 1 << k;
  }
  // A block whose free cells are not all joined inside it is left out: every route is then a path of cells.
  free_[index(bx, by)] = oneComponent(w) ? static_cast<uint8_t>(n) : 0;
  exits_[index(bx, by)] = free_[index(bx, by)] > 0 ? out : 0;
}

// A* with Dial's buckets in a ring: f rises by at most a step (24) plus the heuristic's change (14) at a time.
bool BlockCorridor::route(int32_t from, int32_t to) {
  if (++generation_ == 0) std::fill(stamp_.begin(), stamp_.end(), 0), generation_ = 1;
  constexpr int kRing = 64;
  buckets_.resize(kRing);
  for (auto& b : buckets_) b.clear();
  const int tx = to % stride_, ty = to / stride_;
  auto h = [&](int32_t b) {  // octile in block steps: never more than a route's cost
    const int dx = std::abs(b % stride_ - tx), dy = std::abs(b / stride_ - ty);
    return 10 * std::max(dx, dy) + 4 * std::min(dx, dy);
  };
  cost_[from] = 0, parent_[from] = -1, stamp_[from] = generation_;
  int32_t f = h(from);
  buckets_[f & (kRing - 1)].push_back(from);
  size_t queued = 1;
  int off[8];
  for (int k = 0; k < 8; ++k) off[k] = kDx[k] + kDy[k] * stride_;
  for (; queued > 0; ++f) {
    std::vector<int32_t>& bucket = buckets_[f & (kRing - 1)];
    while (!bucket.empty()) {
      const int32_t u = bucket.back();
      bucket.pop_back();
      --queued;
      const int32_t d = cost_[u];
      if (d + h(u) != f) continue;  // reached more cheaply since
      if (u == to) return true;
      for (int k = 0; k < 8; ++k) {
        if (!(exits_[u] >> k & 1)) continue;  // blocks at the map's edge have no exits off it
        const int32_t v = u + off[k], c = d + stepCost(k, free_[v]);
        if (stamp_[v] == generation_ && c >= cost_[v]) continue;
        cost_[v] = c, parent_[v] = u, stamp_[v] = generation_;
        buckets_[(c + h(v)) & (kRing - 1)].push_back(v);
        ++queued;
      }
    }
  }
  return false;
}

// Breadth first from every block of the route, radius steps out (8-connected: Chebyshev).
void BlockCorridor::widen(int32_t to, int radius) {
  queue_.clear();
  for (int32_t b = to; b != -1; b = parent_[b]) allowed_[b] = 1, queue_.push_back(b);
  std::vector<int32_t> next;
  for (int step = 0; step < radius; ++step) {
    next.clear();
    for (int32_t u : queue_)
      for (int k = 0; k < 8; ++k) {
        const int32_t v = u + kDx[k] + kDy[k] * stride_;
        if (allowed_[v] || free_[v] == 0) continue;  // the padding has no free cells
        allowed_[v] = 1;
        next.push_back(v);
      }
    queue_.swap(next);
  }
}

bool BlockCorridor::solve(int sx, int sy, int gx, int gy, int radius_cells) {
  const int32_t s = index(sx >> kShift, sy >> kShift), g = index(gx >> kShift, gy >> kShift);
  std::fill(allowed_.begin(), allowed_.end(), 0);
  if (free_[s] == 0 || free_[g] == 0 || !route(g, s)) return false;
  widen(s, (radius_cells + kSide - 1) >> kShift);
  return true;
}

void BlockCorridor::openAll() { std::fill(allowed_.begin(), allowed_.end(), 1); }  // split blocks too

size_t BlockCorridor::allowedCount() const {
  return static_cast<size_t>(std::count_if(allowed_.begin(), allowed_.end(), [](uint8_t a) { return a != 0; }));
}

}  // namespace planning
}  // namespace fleet_mapping
