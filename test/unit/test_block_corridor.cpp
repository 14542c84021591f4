// The block corridor the wavefront searches first: a route over blocks is a path over cells, blocks split by a
// wall are left out (and the planner then searches the whole grid), and updates keep it equal to a rebuild.
#include <gtest/gtest.h>

#include "fleet_mapping/planning/block_corridor.h"
#include "fleet_mapping/planning/map_inflater.h"
#include "fleet_mapping/planning/wavefront_planner.h"

namespace fm = fleet_mapping;
namespace fp = fleet_mapping::planning;
namespace fc = fleet_mapping::costmap;

namespace {

// Free 5 cm cells, w x h, with a wall along column wall_x except one free cell at gap_y.
fm::OccupancyGridData walled(int w, int h, int wall_x, int gap_y) {
  fm::OccupancyGridData g;
  g.width = w, g.height = h, g.resolution = 0.05;
  g.data.assign(static_cast<size_t>(w) * h, 0);
  for (int y = 0; y < h; ++y)
    if (y != gap_y) g.data[static_cast<size_t>(y) * w + wall_x] = 100;
  return g;
}

// Obstacles exactly where the map has them: no robot radius, no clearance.
fp::PlannerSettings bare() {
  fp::PlannerSettings s;
  s.robot_radius = 0.0, s.clearance = 0.0;
  return s;
}

fp::SearchGrid searchGrid(const fm::OccupancyGridData& g) {
  fp::MapInflater inflater(bare());
  inflater.setMap(g);
  fp::SearchGrid w;
  w.rebuild(inflater.costmap(), bare());
  return w;
}

// True when free cells of allowed blocks join a to b (8-connected, a diagonal step with both cells beside it
// free, as the wavefront steps).
bool joinedInside(const fp::SearchGrid& w, const fp::BlockCorridor& c, Eigen::Vector2i a, Eigen::Vector2i b) {
  auto free = [&](int x, int y) { return w.contains(x, y) && !fp::SearchGrid::blocked(w.cost(x, y)); };
  std::vector<uint8_t> seen(static_cast<size_t>(w.width()) * w.height(), 0);
  std::vector<Eigen::Vector2i> stack{a};
  seen[static_cast<size_t>(a.y()) * w.width() + a.x()] = 1;
  while (!stack.empty()) {
    const Eigen::Vector2i q = stack.back();
    stack.pop_back();
    if (q == b) return true;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = q.x() + dx, y = q.y() + dy;
        if (!free(x, y) || !c.allowedAt(x, y) || !free(q.x() + dx, q.y()) || !free(q.x(), q.y() + dy)) continue;
        uint8_t& s = seen[static_cast<size_t>(y) * w.width() + x];
        if (!s) s = 1, stack.emplace_back(x, y);
      }
  }
  return false;
}

}  // namespace

TEST(BlockCorridor, ARouteThroughAGapIsAPathOfCells) {
  const auto g = walled(64, 64, 32, 50);  // the wall on a block's first column: no block straddles it
  const fp::SearchGrid w = searchGrid(g);
  fp::BlockCorridor c;
  c.rebuild(w);
  ASSERT_TRUE(c.solve(5, 5, 60, 5, 0));
  EXPECT_TRUE(c.allowedAt(32 + 1, 50));    // the way through the gap
  EXPECT_FALSE(c.allowedAt(40, 20));       // not the empty room beside the route
  EXPECT_TRUE(joinedInside(w, c, {5, 5}, {60, 5}));  // the route alone, no widening, holds a path
  EXPECT_LT(c.allowedCount(), 16u * 16u / 2);
}

TEST(BlockCorridor, ABlockSplitByAWallIsLeftOut) {
  // The wall runs through the middle of blocks: each holds free cells on both sides and is left out (the one
  // with the gap too, for its pocket), so no route crosses, although cells do at the gap.
  auto g = walled(64, 64, 34, 50);
  g.data[49 * 64 + 35] = 100;  // and the block round the gap holds a pocket cut off inside it
  const fp::SearchGrid w = searchGrid(g);
  fp::BlockCorridor c;
  c.rebuild(w);
  EXPECT_FALSE(c.solve(5, 5, 60, 5, 0));
  EXPECT_EQ(c.allowedCount(), 0u);
  // The planner then searches the whole grid and finds the way through the gap.
  fp::WavefrontPlanner p(bare());
  const fp::Plan plan = p.plan(g, g.centreOf({5, 5}), g.centreOf({60, 5}));
  ASSERT_TRUE(plan.ok()) << plan.message;
  EXPECT_GT(plan.length, 2 * 45 * 0.05);  // up to the gap and back down
}

TEST(BlockCorridor, UpdatesEqualARebuild) {
  auto g = walled(70, 61, 32, 50);  // sides that are not whole blocks
  fp::MapInflater inflater(bare());
  inflater.setMap(g);
  fp::SearchGrid w;
  w.rebuild(inflater.costmap(), bare());
  fp::BlockCorridor live;
  live.rebuild(w);
  ASSERT_TRUE(live.solve(5, 5, 66, 5, 0));
  // Close the gap: no route; open another lower down: the route moves there.
  for (const auto& [y, v] : {std::pair<int, int8_t>{50, 100}, std::pair<int, int8_t>{20, 0}}) {
    fc::GridPatch patch{32, y, 1, 1, {v}};
    fc::CellBox changed;
    std::string why;
    ASSERT_TRUE(inflater.applyUpdate(patch, changed, why)) << why;
    w.update(inflater.costmap(), bare(), changed);
    live.update(w, changed);
    g.data[static_cast<size_t>(y) * g.width + 32] = v;
  }
  fp::BlockCorridor fresh;
  fresh.rebuild(searchGrid(g));
  ASSERT_TRUE(live.solve(5, 5, 66, 5, 2));
  ASSERT_TRUE(fresh.solve(5, 5, 66, 5, 2));
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) ASSERT_EQ(live.allowedAt(x, y), fresh.allowedAt(x, y)) << x << ", " << y;
  EXPECT_TRUE(live.allowedAt(33, 20));
  EXPECT_FALSE(live.allowedAt(33, 50));
}

TEST(BlockCorridor, AFarPlanSearchesTheCorridorNotTheRoom) {
  // A 20 m x 20 m room with a wall across it but for a door at one end: the plan keeps to the corridor.
  const auto g = walled(400, 400, 200, 380);
  fp::PlannerSettings s = bare();
  s.corridor_half_width = 1.0;
  fp::WavefrontPlanner p(s);
  const fp::Plan plan = p.plan(g, {2.0, 1.0}, {18.0, 1.0});
  ASSERT_TRUE(plan.ok()) << plan.message;
  EXPECT_LT(plan.expanded, 400u * 400u / 4);  // about 2 m x 52 m of corridor, not the 160000-cell room
  EXPECT_LT(plan.length, 1.02 * (2 * std::hypot(8.0, 18.0)));
  s.corridor_half_width = 0.0;
  EXPECT_ANY_THROW(s.validate());
}

TEST(BlockCorridor, ADiagonalStepNeedsBothCellsBesideItFree) {
  // Two free blocks that meet only at a corner, the blocks beside the corner solid: no step joins them.
  fm::OccupancyGridData g = walled(8, 8, 0, 0);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) g.data[static_cast<size_t>(y) * 8 + x] = (x < 4) == (y < 4) ? 0 : 100;
  fp::BlockCorridor c;
  c.rebuild(searchGrid(g));
  EXPECT_FALSE(c.solve(1, 1, 6, 6, 0));
  g.data[3 * 8 + 4] = g.data[4 * 8 + 3] = 0;  // the cells beside the corner free: joined
  c.rebuild(searchGrid(g));
  EXPECT_TRUE(c.solve(1, 1, 6, 6, 0));
}
