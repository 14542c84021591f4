#include "fleet_mapping/planning/wavefront_planner.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdlib>

namespace fleet_mapping {
namespace planning {
namespace {

constexpr int32_t kInf = INT32_MAX;

Eigen::Vector2i cellOf(const OccupancyGridData& g, const Eigen::Vector2d& p) {
  return {static_cast<int>(std::floor((p.x() - g.origin.x()) / g.resolution)),
          static_cast<int>(std::floor((p.y() - g.origin.y()) / g.resolution))};
}

Eigen::Vector2d centreOf(const OccupancyGridData& g, const Eigen::Vector2i& c) {
  return g.origin + g.resolution * Eigen::Vector2d(c.x() + 0.5, c.y() + 0.5);
}

// Octile distance in tenths of a cell: consistent with steps of 10 (straight) and 14 (diagonal).
inline int32_t octile(int dx, int dy) {
  dx = std::abs(dx), dy = std::abs(dy);
  return 10 * std::max(dx, dy) + 4 * std::min(dx, dy);
}

}  // namespace

WavefrontPlanner::WavefrontPlanner(const PlannerSettings& s) : s_(s) { s_.validate(); }

bool WavefrontPlanner::search(const CostWindow& w, const Eigen::Vector2i& start, const Eigen::Vector2i& goal,
                              Plan& plan) {
  const int S = w.stride();
  const std::vector<uint8_t>& cost = w.costs();
  g_.assign(cost.size(), kInf);
  parent_.assign(cost.size(), -1);
  const int s_idx = w.index(start.x(), start.y()), g_idx = w.index(goal.x(), goal.y());
  const int sx = s_idx % S, sy = s_idx / S;
  auto h = [&](int x, int y) { return s_.goal_directed ? octile(x - sx, y - sy) : 0; };
  // f = g + h grows by at most 2 * (largest step) per relaxation: a ring of that many buckets suffices.
  const int max_step = 14 + (s_.maxCellCost() * 14 + 9) / 10;
  const size_t ring = static_cast<size_t>(2 * max_step + 1);
  buckets_.resize(ring);
  for (auto& b : buckets_) b.clear();
  g_[g_idx] = 0;
  int64_t f = h(g_idx % S, g_idx / S);
  buckets_[f % ring].push_back(g_idx);
  size_t queued = 1;
  static const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  const int off[8] = {1, -1, S, -S, S + 1, -S + 1, S - 1, -S - 1};
  while (queued > 0) {
    std::vector<int32_t>& bucket = buckets_[f % ring];
    if (bucket.empty()) {
      ++f;
      continue;
    }
    const int32_t u = bucket.back();
    bucket.pop_back();
    --queued;
    const int ux = u % S, uy = u / S;
    if (g_[u] + h(ux, uy) != f) continue;  // a stale entry
    ++plan.expanded;
    if (u == s_idx) break;
    for (int k = 0; k < 8; ++k) {
      const int32_t v = u + off[k];  // the padded border is blocked: no bounds checks
      if (CostWindow::blocked(cost[v])) continue;
      // No corner cutting: a diagonal step needs both straight neighbours free.
      if (k >= 4 && (CostWindow::blocked(cost[u + dx[k]]) || CostWindow::blocked(cost[u + dy[k] * S]))) continue;
      const int32_t step = k < 4 ? 10 + cost[v] : 14 + (cost[v] * 14 + 5) / 10;
      const int32_t gv = g_[u] + step;
      if (gv >= g_[v]) continue;
      g_[v] = gv;
      parent_[v] = u;
      buckets_[(gv + h(ux + dx[k], uy + dy[k])) % ring].push_back(v);
      ++queued;
    }
  }
  if (g_[s_idx] == kInf) return false;
  plan.cells.clear();
  for (int32_t i = s_idx; i != -1; i = parent_[i]) plan.cells.emplace_back(w.gridX(i), w.gridY(i));
  return true;
}

void WavefrontPlanner::setMap(const OccupancyGridData& grid) {
  grid_ = grid;
  cached_.reset();
}

Plan WavefrontPlanner::plan(const OccupancyGridData& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  setMap(grid);
  return plan(start, goal);
}

const CostWindow& WavefrontPlanner::window(int x0, int y0, int x1, int y1) {
  x0 = std::max(0, x0), y0 = std::max(0, y0), x1 = std::min(grid_.width, x1), y1 = std::min(grid_.height, y1);
  const bool covered = cached_ && cached_->contains(x0, y0) && cached_->contains(x1 - 1, y1 - 1);
  if (!covered) cached_ = std::make_unique<CostWindow>(grid_, x0, y0, x1, y1, s_);
  return *cached_;
}

Plan WavefrontPlanner::plan(const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  const OccupancyGridData& grid = grid_;
  Plan plan;
  if (grid.width <= 0 || grid.height <= 0 || grid.data.size() != static_cast<size_t>(grid.width) * grid.height) {
    plan.status = PlanStatus::NoMap;
    plan.message = toString(plan.status);
    return plan;
  }
  const Eigen::Vector2i sc = cellOf(grid, start), gc = cellOf(grid, goal);
  auto fail = [&](PlanStatus st) {
    plan.status = st;
    plan.message = toString(st);
    plan.cells.clear();
    return plan;
  };
  if (!grid.inside(sc.x(), sc.y())) return fail(PlanStatus::StartOutsideMap);
  if (!grid.inside(gc.x(), gc.y())) return fail(PlanStatus::GoalOutsideMap);
  if (grid.at(sc.x(), sc.y()) >= s_.occupied_threshold) return fail(PlanStatus::StartInObstacle);
  for (double margin = s_.initial_window;; margin += s_.window_growth) {
    const int m = static_cast<int>(std::ceil(margin / grid.resolution));
    const int x0 = std::min(sc.x(), gc.x()) - m, y0 = std::min(sc.y(), gc.y()) - m;
    const int x1 = std::max(sc.x(), gc.x()) + m + 1, y1 = std::max(sc.y(), gc.y()) + m + 1;
    const CostWindow& base = window(x0, y0, x1, y1);
    ++plan.windows;
    if (CostWindow::blocked(base.cost(gc.x(), gc.y()))) return fail(PlanStatus::GoalInObstacle);
    std::unique_ptr<CostWindow> escaped;  // a start in the inflated zone: this plan's own copy, opened up
    if (base.cost(sc.x(), sc.y()) == CostWindow::kInflated) {
      escaped = std::make_unique<CostWindow>(base);
      escaped->allowEscapeFrom(grid, s_, sc.x(), sc.y(), static_cast<uint8_t>(std::min(200, s_.maxCellCost() + 1)));
    }
    const CostWindow& w = escaped ? *escaped : base;
    if (search(w, sc, gc, plan)) {
      const std::vector<Eigen::Vector2i> cells = s_.smooth ? shortcut(plan.cells, w) : plan.cells;
      plan.path.clear();
      plan.path.push_back(start);
      for (size_t i = 1; i + 1 < cells.size(); ++i) plan.path.push_back(centreOf(grid, cells[i]));
      plan.path.push_back(goal);
      plan.length = pathLength(plan.path);
      plan.status = PlanStatus::Ok;
      plan.message = "ok";
      return plan;
    }
    if (x0 <= 0 && y0 <= 0 && x1 >= grid.width && y1 >= grid.height) return fail(PlanStatus::NoPath);
  }
}

bool lineOfSight(const Eigen::Vector2i& a, const Eigen::Vector2i& b, const CostWindow& w) {
  // Supercover-style walk: every cell the segment passes through, corners included.
  int x = a.x(), y = a.y();
  const int dx = std::abs(b.x() - a.x()), dy = std::abs(b.y() - a.y());
  const int sx = b.x() > a.x() ? 1 : -1, sy = b.y() > a.y() ? 1 : -1;
  int err = dx - dy;
  for (int n = dx + dy; n > 0; --n) {
    if (!w.contains(x, y) || CostWindow::blocked(w.cost(x, y))) return false;
    const int e2 = 2 * err;
    if (e2 > -dy && e2 < dx) {  // through a corner: both side cells must be free
      if (!w.contains(x + sx, y) || CostWindow::blocked(w.cost(x + sx, y)) || !w.contains(x, y + sy) ||
          CostWindow::blocked(w.cost(x, y + sy)))
        return false;
      err -= dy, x += sx, err += dx, y += sy, --n;
    } else if (e2 > -dy) {
      err -= dy, x += sx;
    } else {
      err += dx, y += sy;
    }
  }
  return w.contains(b.x(), b.y()) && !CostWindow::blocked(w.cost(b.x(), b.y()));
}

std::vector<Eigen::Vector2i> shortcut(const std::vector<Eigen::Vector2i>& cells, const CostWindow& w) {
  if (cells.size() < 3) return cells;
  std::vector<Eigen::Vector2i> out{cells.front()};
  size_t i = 0;
  while (i + 1 < cells.size()) {
    size_t j = i + 1;
    while (j + 1 < cells.size() && lineOfSight(cells[i], cells[j + 1], w)) ++j;
    out.push_back(cells[j]);
    i = j;
  }
  return out;
}

}  // namespace planning
}  // namespace fleet_mapping
