#include "fleet_mapping/planning/wavefront_planner.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdlib>

namespace fleet_mapping {
namespace planning {

namespace fc = costmap;

namespace {

constexpr int32_t kInf = INT32_MAX;

// Octile distance in tenths of a cell: consistent with steps of 10 (straight) and 14 (diagonal).
inline int32_t octile(int dx, int dy) {
  dx = std::abs(dx), dy = std::abs(dy);
  return 10 * std::max(dx, dy) + 4 * std::min(dx, dy);
}

// The cells a change list names, as a box.
fc::CellBox boxOf(const std::vector<std::pair<int, uint8_t>>& changed, const SearchGrid& g) {
  fc::CellBox box;
  for (const auto& c : changed) {
    const int x = g.gridX(c.first), y = g.gridY(c.first);
    box = box.united(fc::CellBox{x, y, x + 1, y + 1});
  }
  return box;
}

}  // namespace

WavefrontPlanner::WavefrontPlanner(const PlannerSettings& s) : s_(s) { s_.validate(); }

void WavefrontPlanner::setCostmap(const fc::Costmap& c) {
  own_ = c;
  source_ = &own_;
  rebuildGrid();
}

void WavefrontPlanner::updateCostmap(const fc::Costmap& c, const fc::CellBox& changed) {
  if (source_ != &own_ || !c.geometry().sameGeometry(own_.geometry())) return setCostmap(c);
  const fc::CellBox box = changed.clipped(c.width(), c.height());
  for (int y = box.y0; y < box.y1; ++y)
    std::copy_n(&c.costs()[c.index(box.x0, y)], box.width(), &own_.costs()[own_.index(box.x0, y)]);
  updateGrid(box);
}

bool WavefrontPlanner::updateCostmap(const fc::GridPatch& patch, std::string& why) {
  if (source_ != &own_) return why = "a costmap update before any costmap", false;
  why = patch.problemFor(own_.width(), own_.height());
  if (!why.empty()) return false;
  for (int r = 0; r < patch.height; ++r)
    for (int c = 0; c < patch.width; ++c)
      own_.setCost(patch.x + c, patch.y + r, fc::occupancyToCost(patch.data[static_cast<size_t>(r) * patch.width + c]));
  updateGrid(patch.box());
  return true;
}

void WavefrontPlanner::setMap(const OccupancyGridData& grid) {
  if (!inflater_) inflater_ = std::make_unique<MapInflater>(s_);
  inflater_->setMap(grid);
  source_ = &inflater_->costmap();
  rebuildGrid();
}

bool WavefrontPlanner::updateMap(const fc::GridPatch& patch, std::string& why) {
  if (!inflater_ || source_ != &inflater_->costmap()) return why = "a map update before any map", false;
  fc::CellBox changed;
  if (!inflater_->applyUpdate(patch, changed, why)) return false;
  updateGrid(changed);
  return true;
}

Plan WavefrontPlanner::plan(const OccupancyGridData& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  if (grid.width <= 0 || grid.height <= 0 || grid.data.size() != grid.cells()) {
    Plan plan;
    plan.status = PlanStatus::NoMap;
    plan.message = toString(plan.status);
    return plan;
  }
  setMap(grid);
  return plan(start, goal);
}

void WavefrontPlanner::rebuildGrid() {
  grid_.rebuild(*source_, s_);
  corridor_.rebuild(grid_);
}

int WavefrontPlanner::corridorCells() const {
  return static_cast<int>(std::ceil(s_.corridor_half_width / grid_.geometry().resolution));
}

void WavefrontPlanner::updateGrid(const fc::CellBox& changed) {
  // The footprint rule for unknown space reaches robot_radius beyond a changed cell.
  const int r = static_cast<int>(std::ceil(s_.robot_radius / source_->geometry().resolution)) + 1;
  const fc::CellBox box = changed.grown(r).clipped(source_->width(), source_->height());
  grid_.update(*source_, s_, box);
  corridor_.update(grid_, box);
}

// Each search stamps the cells it reached 2 * generation_ (open) or one more (expanded): a new generation
// forgets every stamp at once.
void WavefrontPlanner::nextGeneration() {
  if (nodes_.size() != grid_.costs().size() || ++generation_ >= (1u << 31)) {
    nodes_.assign(grid_.costs().size(), Node{kInf, -1, 0});
    generation_ = 1;
  }
}

bool WavefrontPlanner::boxedIn(const Eigen::Vector2i& from, const Eigen::Vector2i& other, size_t limit, Plan& plan) {
  nextGeneration();
  const std::vector<uint8_t>& cost = grid_.costs();
  const int S = grid_.stride(), target = grid_.index(other.x(), other.y());
  queue_.clear();
  queue_.push_back(grid_.index(from.x(), from.y()));
  const uint32_t seen = 2 * generation_;
  nodes_[queue_[0]].stamp = seen;
  const int off[4] = {1, -1, S, -S};  // 8-connected without corner cutting reaches what 4-connected does
  for (size_t head = 0; head < queue_.size(); ++head) {
    if (queue_.size() > limit) return false;
    const int32_t u = queue_[head];
    ++plan.expanded;
    if (u == target) return false;
    for (int o : off) {
      const int32_t v = u + o;  // the padded border is blocked: no bounds checks
      if (nodes_[v].stamp == seen || SearchGrid::blocked(cost[v])) continue;
      nodes_[v].stamp = seen;
      queue_.push_back(v);
    }
  }
  return true;
}

bool WavefrontPlanner::search(const Eigen::Vector2i& start, const Eigen::Vector2i& goal, Plan& plan) {
  nextGeneration();
  const int S = grid_.stride();
  const uint8_t* cost = grid_.costs().data();
  const int s_idx = grid_.index(start.x(), start.y()), g_idx = grid_.index(goal.x(), goal.y());
  const int sx = start.x(), sy = start.y();
  // The octile distance to the start, times heuristic_weight (in 16ths): above 1 the order leans on it, so
  // fewer cells are expanded for a path at most that much dearer.
  const int wq = s_.goal_directed ? static_cast<int>(std::lround(s_.heuristic_weight * 16.0)) : 0;
  auto h = [&](int x, int y) { return (octile(x - sx, y - sy) * wq) >> 4; };
  // Only cells in the corridor's blocks.
  const uint8_t* allowed = corridor_.allowed();
  const int bs = corridor_.stride(), b0 = corridor_.index(0, 0);
  auto inCorridor = [&](int x, int y) {
    return allowed[b0 + (y >> BlockCorridor::kShift) * bs + (x >> BlockCorridor::kShift)] != 0;
  };
  Node* node = nodes_.data();
  const uint32_t open = 2 * generation_, closed = open + 1;
  // f = g + h rises by at most the largest step plus the weighted heuristic's largest change per relaxation
  // (it may fall when the weight is above 1: such cells go to the current bucket): a ring of twice that suffices.
  const int max_rise = 14 + (s_.maxCellCost() * 14 + 9) / 10 + (14 * wq + 15) / 16;
  size_t ring = 1;  // a power of two, so that a bucket is found by a mask, not a 64-bit division
  while (ring < static_cast<size_t>(2 * max_rise + 1)) ring <<= 1;
  const size_t mask = ring - 1;
  buckets_.resize(ring);
  for (auto& b : buckets_) b.clear();
  std::vector<Entry>* const bucket_of = buckets_.data();  // a local: the stores below could alias members
  node[g_idx] = {0, -1, open};
  int64_t f = h(goal.x(), goal.y());
  bucket_of[f & mask].push_back({goal.x(), goal.y(), 0});
  size_t queued = 1;
  const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  const int off[8] = {1, -1, S, -S, S + 1, -S + 1, S - 1, -S - 1};
  size_t slot = static_cast<size_t>(f) & mask;
  while (queued > 0) {
    std::vector<Entry>& bucket = bucket_of[slot];
    if (bucket.empty()) {
      ++f, slot = (slot + 1) & mask;
      continue;
    }
    const Entry e = bucket.back();
    bucket.pop_back();
    --queued;
    const int32_t u = (e.y + 1) * S + e.x + 1, gu = node[u].g;  // SearchGrid::index(), inline
    // Stale: reached more cheaply since, or expanded already (never twice, as weighted A* without reopening).
    if (e.g != gu || node[u].stamp == closed) continue;
    node[u].stamp = closed;
    ++plan.expanded;
    if (u == s_idx) break;
    for (int k = 0; k < 8; ++k) {
      const int32_t v = u + off[k];  // the padded border is blocked: no bounds checks
      const uint8_t cv = cost[v];
      if (SearchGrid::blocked(cv)) continue;
      // No corner cutting: a diagonal step needs both straight neighbours free.
      if (k >= 4 && (SearchGrid::blocked(cost[u + dx[k]]) || SearchGrid::blocked(cost[u + dy[k] * S]))) continue;
      const int32_t gv = gu + (k < 4 ? 10 + cv : 14 + (cv * 14 + 5) / 10);
      Node& n = node[v];
      if (n.stamp == closed || (n.stamp == open && gv >= n.g)) continue;
      const int x = e.x + dx[k], y = e.y + dy[k];
      if (!inCorridor(x, y)) continue;
      n = {gv, u, open};
      const int64_t fv = gv + h(x, y);
      bucket_of[fv < f ? slot : static_cast<size_t>(fv) & mask].push_back({x, y, gv});
      ++queued;
    }
  }
  if (node[s_idx].stamp != closed) return false;
  plan.cells.clear();
  for (int32_t i = s_idx; i != -1; i = node[i].parent) plan.cells.emplace_back(grid_.gridX(i), grid_.gridY(i));
  return true;
}

Plan WavefrontPlanner::plan(const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  Plan plan;
  auto fail = [&](PlanStatus st) {
    plan.status = st;
    plan.message = toString(st);
    plan.cells.clear();
    return plan;
  };
  if (!hasMap()) return fail(PlanStatus::NoMap);
  const GridGeometry& geo = grid_.geometry();
  const Eigen::Vector2i sc = geo.cellOf(start), gc = geo.cellOf(goal);
  if (!geo.inside(sc.x(), sc.y())) return fail(PlanStatus::StartOutsideMap);
  if (!geo.inside(gc.x(), gc.y())) return fail(PlanStatus::GoalOutsideMap);
  const uint8_t start_cost = source_->cost(sc.x(), sc.y());
  if (start_cost == fc::kLethal || (start_cost == fc::kNoInformation && !s_.unknown_traversable))
    return fail(PlanStatus::StartInObstacle);
  if (SearchGrid::blocked(grid_.cost(gc.x(), gc.y()))) return fail(PlanStatus::GoalInObstacle);
  // A start in the inscribed zone: open the way out for this plan only.
  const auto opened = grid_.openEscape(*source_, s_, sc.x(), sc.y(), static_cast<uint8_t>(std::min(200, s_.maxCellCost() + 1)));
  const fc::CellBox escape = boxOf(opened, grid_);
  corridor_.update(grid_, escape);
  const size_t limit = std::max<size_t>(2000, geo.cells() / 32);
  // A start boxed in is found by a small flood; then the corridor round the route over blocks, and the whole
  // grid when there is no such route or the corridor holds no path (a block left out can hide one).
  bool found = !boxedIn(sc, gc, limit, plan);
  if (found && !(corridor_.solve(sc.x(), sc.y(), gc.x(), gc.y(), corridorCells()) && search(sc, gc, plan))) {
    corridor_.openAll();
    found = search(sc, gc, plan);
  }
  if (found) {
    const std::vector<Eigen::Vector2i> cells = s_.smooth ? shortcut(plan.cells, grid_) : plan.cells;
    plan.path.clear();
    plan.path.push_back(start);
    for (size_t i = 1; i + 1 < cells.size(); ++i) plan.path.push_back(geo.centreOf(cells[i]));
    plan.path.push_back(goal);
    plan.length = pathLength(plan.path);
    plan.status = PlanStatus::Ok;
    plan.message = "ok";
  }
  grid_.restore(opened);
  corridor_.update(grid_, escape);
  return found ? plan : fail(PlanStatus::NoPath);
}

bool lineOfSight(const Eigen::Vector2i& a, const Eigen::Vector2i& b, const SearchGrid& w) {
  // Supercover-style walk: every cell the segment passes through, corners included.
  int x = a.x(), y = a.y();
  const int dx = std::abs(b.x() - a.x()), dy = std::abs(b.y() - a.y());
  const int sx = b.x() > a.x() ? 1 : -1, sy = b.y() > a.y() ? 1 : -1;
  int err = dx - dy;
  for (int n = dx + dy; n > 0; --n) {
    if (!w.contains(x, y) || SearchGrid::blocked(w.cost(x, y))) return false;
    const int e2 = 2 * err;
    if (e2 > -dy && e2 < dx) {  // through a corner: both side cells must be free
      if (!w.contains(x + sx, y) || SearchGrid::blocked(w.cost(x + sx, y)) || !w.contains(x, y + sy) ||
          SearchGrid::blocked(w.cost(x, y + sy)))
        return false;
      err -= dy, x += sx, err += dx, y += sy, --n;
    } else if (e2 > -dy) {
      err -= dy, x += sx;
    } else {
      err += dx, y += sy;
    }
  }
  return w.contains(b.x(), b.y()) && !SearchGrid::blocked(w.cost(b.x(), b.y()));
}

std::vector<Eigen::Vector2i> shortcut(const std::vector<Eigen::Vector2i>& cells, const SearchGrid& w) {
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
