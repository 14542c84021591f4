#include <gtest/gtest.h>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/planning/grid_search.h"
#include "fleet_mapping/planning/map_inflater.h"
#include "fleet_mapping/planning/ompl_planner.h"
#include "fleet_mapping/planning/planner_params.h"
#include "fleet_mapping/planning/wavefront_planner.h"

namespace fm = fleet_mapping;
namespace fp = fleet_mapping::planning;

namespace {

// An empty grid (free, 5 cm cells) of w x h cells at the origin.
fm::OccupancyGridData grid(int w, int h, int8_t fill = 0) {
  fm::OccupancyGridData g;
  g.width = w, g.height = h, g.resolution = 0.05;
  g.data.assign(static_cast<size_t>(w) * h, fill);
  return g;
}

void wallX(fm::OccupancyGridData& g, int x, int y0, int y1, int8_t v = 100) {
  for (int y = y0; y < y1; ++y) g.data[static_cast<size_t>(y) * g.width + x] = v;
}

fp::PlannerSettings settings() {
  fp::PlannerSettings s;
  s.robot_radius = 0.1;  // two cells
  s.clearance = 0.1;
  return s;
}

// No point of the path is nearer an obstacle than the robot's radius (sampled every 1 cm).
bool keepsClear(const fm::OccupancyGridData& g, const std::vector<Eigen::Vector2d>& path, double r) {
  for (size_t i = 1; i < path.size(); ++i)
    for (double t = 0; t <= 1.0; t += 0.01 / std::max(0.01, (path[i] - path[i - 1]).norm())) {
      const Eigen::Vector2d p = path[i - 1] + t * (path[i] - path[i - 1]);
      for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x)
          if (g.at(x, y) >= 50 && (p - g.resolution * Eigen::Vector2d(x + 0.5, y + 0.5)).norm() < r) return false;
    }
  return true;
}

}  // namespace

TEST(Wavefront, GoesAroundAWallAndKeepsClearOfIt) {
  auto g = grid(60, 40);
  wallX(g, 30, 0, 32);  // gap at the top
  fp::WavefrontPlanner p(settings());
  const fp::Plan plan = p.plan(g, {0.5, 0.5}, {2.5, 0.5});
  ASSERT_TRUE(plan.ok()) << plan.message;
  EXPECT_TRUE(keepsClear(g, plan.path, 0.1 - 0.025));  // within half a cell of the radius
  EXPECT_GT(plan.length, 2.0 * 1.5);                     // it had to go up and round
  EXPECT_NEAR(plan.path.front().x(), 0.5, 1e-9);
  EXPECT_NEAR(plan.path.back().x(), 2.5, 1e-9);
}

// A wall one cell thick along a diagonal touches only at corners: a path must not slip between two of its cells,
// neither in the search nor in the smoothing; it goes round the wall's end. (No inflation: a tiny robot.)
TEST(Wavefront, NeverCutsBetweenTheCellsOfADiagonalWall) {
  auto g = grid(40, 40);
  for (int k = 0; k < 34; ++k) g.data[static_cast<size_t>(k) * g.width + k] = 100;  // open at the top right
  fp::PlannerSettings s = settings();
  s.robot_radius = 0.01, s.clearance = 0.0;
  fp::WavefrontPlanner p(s);
  const fp::Plan plan = p.plan(g, {30.5 * 0.05, 5.5 * 0.05}, {5.5 * 0.05, 30.5 * 0.05});
  ASSERT_TRUE(plan.ok()) << plan.message;
  EXPECT_GT(plan.length, 2.5) << "crossed the diagonal (the straight line is 1.77 m)";
  for (size_t i = 1; i < plan.path.size(); ++i) {  // below the diagonal until past the wall's end, then above
    const Eigen::Vector2d a = plan.path[i - 1] / 0.05, b = plan.path[i] / 0.05;
    const bool crosses = (a.x() - a.y()) * (b.x() - b.y()) < 0.0;
    if (crosses) EXPECT_GT(std::min(a.x() + a.y(), b.x() + b.y()) / 2.0, 33.0) << "crossed at " << a.transpose() << " -> " << b.transpose();
  }
}

TEST(Wavefront, UnreachableGoalSaysNoPath) {
  auto g = grid(60, 40);
  wallX(g, 30, 0, 40);
  fp::WavefrontPlanner p(settings());
  const fp::Plan plan = p.plan(g, {0.5, 0.5}, {2.5, 0.5});
  EXPECT_EQ(plan.status, fp::PlanStatus::NoPath);
  EXPECT_TRUE(plan.path.empty());
}

TEST(Wavefront, ABoxedInStartIsAnsweredWithoutFloodingTheMap) {
  auto g = grid(400, 400);
  for (int k = 190; k <= 210; ++k)  // a closed square round the start, 1 m across
    for (auto [x, y] : {std::pair{k, 190}, {k, 210}, {190, k}, {210, k}}) g.data[static_cast<size_t>(y) * 400 + x] = 100;
  fp::WavefrontPlanner p(settings());
  const fp::Plan boxed = p.plan(g, {10.0, 10.0}, {2.0, 2.0});
  EXPECT_EQ(boxed.status, fp::PlanStatus::NoPath);
  EXPECT_LT(boxed.expanded, 1000u);  // the few free cells inside the square, not the 150000 outside
  const fp::Plan sealed_goal = p.plan({2.0, 2.0}, {10.0, 10.0});
  EXPECT_EQ(sealed_goal.status, fp::PlanStatus::NoPath);
  EXPECT_LT(sealed_goal.expanded, 10000u);  // the wavefront from the goal runs out inside the square
}

TEST(Wavefront, GoalInOrNextToAnObstacleIsRefused) {
  auto g = grid(60, 40);
  wallX(g, 30, 0, 20);
  fp::WavefrontPlanner p(settings());
  EXPECT_EQ(p.plan(g, {0.5, 0.5}, {30 * 0.05 + 0.02, 0.5}).status, fp::PlanStatus::GoalInObstacle);
  EXPECT_EQ(p.plan(g, {0.5, 0.5}, {31 * 0.05 + 0.02, 0.5}).status, fp::PlanStatus::GoalInObstacle);  // 1 cell off
  EXPECT_EQ(p.plan(g, {0.5, 0.5}, {9.0, 0.5}).status, fp::PlanStatus::GoalOutsideMap);
  EXPECT_EQ(p.plan(g, {-1.0, 0.5}, {0.5, 0.5}).status, fp::PlanStatus::StartOutsideMap);
  EXPECT_EQ(p.plan(fm::OccupancyGridData{}, {0, 0}, {1, 1}).status, fp::PlanStatus::NoMap);
}

TEST(Wavefront, StartInsideTheInflatedZoneMayEscape) {
  auto g = grid(60, 40);
  wallX(g, 30, 0, 40);
  fp::WavefrontPlanner p(settings());
  // One cell from the wall: inside the robot's radius, but free; the goal is on the same side.
  const fp::Plan plan = p.plan(g, {29 * 0.05 + 0.025, 1.0}, {0.5, 1.0});
  ASSERT_TRUE(plan.ok()) << plan.message;
  EXPECT_LT(plan.path[1].x(), plan.path[0].x());  // it leaves the wall first
}

TEST(Wavefront, EscapingTheInflatedZoneNeverMovesCloserToAnObstacle) {
  auto g = grid(60, 40);
  wallX(g, 30, 0, 10);
  wallX(g, 30, 12, 40);  // a two-cell gap: narrower than the robot (radius two cells)
  fp::WavefrontPlanner p(settings());
  // Next to the wall, near the gap: the inflated zone around the start reaches into the gap.
  const fp::Plan plan = p.plan(g, {29 * 0.05 + 0.025, 14 * 0.05 + 0.025}, {2.5, 0.5});
  EXPECT_EQ(plan.status, fp::PlanStatus::NoPath) << "went through a gap narrower than the robot";
}

TEST(Wavefront, UnknownSpacePolicy) {
  auto g = grid(60, 40);
  wallX(g, 30, 0, 40, -1);  // a band of unknown cells between start and goal
  fp::PlannerSettings s = settings();
  EXPECT_TRUE(fp::WavefrontPlanner(s).plan(g, {0.5, 0.5}, {2.5, 0.5}).ok());
  s.unknown_traversable = false;
  EXPECT_EQ(fp::WavefrontPlanner(s).plan(g, {0.5, 0.5}, {2.5, 0.5}).status, fp::PlanStatus::NoPath);
}

// unknown_clearance: with unknown space not traversable, the footprint keeps out of it too (the exploration runs'
// robots touched obstacles hidden in cells their footprint overlapped); 0 keeps only the path's own cells known.
TEST(Wavefront, UnknownClearanceKeepsTheFootprintOutOfUnseenSpace) {
  auto g = grid(80, 60);
  wallX(g, 40, 0, 28, -1);  // unseen cells from the bottom edge up to 1.4 m; the way round passes above them
  fp::PlannerSettings s = settings();
  s.unknown_traversable = false;
  auto nearest = [&](const fp::Plan& plan) {
    double d = 1e9;
    for (size_t i = 1; i < plan.path.size(); ++i)
      for (double t = 0; t <= 1.0; t += 0.01) {
        const Eigen::Vector2d p = plan.path[i - 1] + t * (plan.path[i] - plan.path[i - 1]);
        d = std::min(d, (p - Eigen::Vector2d(2.025, std::min(p.y(), 1.375))).norm());
      }
    return d;
  };
  const fp::Plan hugging = fp::WavefrontPlanner(s).plan(g, {0.5, 0.5}, {3.5, 0.5});
  ASSERT_TRUE(hugging.ok()) << hugging.message;
  EXPECT_LT(nearest(hugging), s.robot_radius);
  s.unknown_clearance = s.robot_radius;
  const fp::Plan clear = fp::WavefrontPlanner(s).plan(g, {0.5, 0.5}, {3.5, 0.5});
  ASSERT_TRUE(clear.ok()) << clear.message;
  EXPECT_GE(nearest(clear), s.robot_radius);
}

// Unseen cells within the robot's radius of a wall (a pillar seen from one side: its face, its unseen inside) are
// still unseen space to unknown_clearance, not the wall's inflation: the office run's robot, planned round the
// pillar's unseen side 0.2 m from it, pushed into it for 6 s.
TEST(Wavefront, UnknownClearanceCountsUnseenCellsInAWallsInflation) {
  auto g = grid(80, 60);
  wallX(g, 40, 0, 28);  // the seen face; behind it five columns nobody has seen, then free space
  for (int x = 41; x <= 45; ++x) wallX(g, x, 0, 28, -1);
  fp::PlannerSettings s = settings();
  s.robot_radius = 0.25, s.clearance = 0.0;  // five cells: the face's inscribed zone covers the unseen ones
  s.unknown_traversable = false;
  s.unknown_clearance = s.robot_radius;
  const fp::Plan plan = fp::WavefrontPlanner(s).plan(g, {0.5, 0.5}, {2.9, 0.5});  // down the unseen side
  ASSERT_TRUE(plan.ok()) << plan.message;
  double nearest = 1e9;  // from the path to the unseen cells' centres
  for (size_t i = 1; i < plan.path.size(); ++i)
    for (double t = 0; t <= 1.0; t += 0.01) {
      const Eigen::Vector2d p = plan.path[i - 1] + t * (plan.path[i] - plan.path[i - 1]);
      nearest = std::min(nearest, (p - Eigen::Vector2d(2.275, std::min(p.y(), 1.375))).norm());
    }
  EXPECT_GE(nearest, s.robot_radius - 1e-9);
}

TEST(Wavefront, FindsTheWayRoundFarFromTheDirectLine) {
  auto g = grid(200, 200);
  wallX(g, 100, 0, 180);  // the only way round is 4.5 m up
  fp::WavefrontPlanner p(settings());
  const fp::Plan plan = p.plan(g, {4.0, 1.0}, {6.0, 1.0});
  ASSERT_TRUE(plan.ok()) << plan.message;
  double top = 0.0;
  for (const auto& q : plan.path) top = std::max(top, q.y());
  EXPECT_GT(top, 9.0);
}

TEST(Wavefront, SmoothedPathIsNoLongerThanTheOptimal8ConnectedOne) {
  auto g = grid(120, 80);
  wallX(g, 40, 0, 60);
  wallX(g, 80, 20, 80);
  fp::PlannerSettings s = settings();
  s.clearance = 0.0;  // pure length, as the reference measures it
  fp::WavefrontPlanner p(s);
  const fp::Plan plan = p.plan(g, {0.5, 0.5}, {5.5, 3.5});
  ASSERT_TRUE(plan.ok()) << plan.message;
  fp::MapInflater inflater(s);
  inflater.setMap(g);
  fp::SearchGrid w;
  w.rebuild(inflater.costmap(), s);
  const double optimal = fp::dijkstra8Length(w, plan.cells.front(), plan.cells.back()) * g.resolution;
  EXPECT_LE(plan.length, optimal * 1.0 + 0.05);
  EXPECT_GT(fp::bfs4Steps(w, plan.cells.front(), plan.cells.back()) * g.resolution, optimal);  // 4-connected is longer
  EXPECT_TRUE(keepsClear(g, plan.path, 0.1 - 0.025));
}

TEST(Wavefront, AWeightedHeuristicExpandsFewerCellsForAPathNearlyAsShort) {
  auto g = grid(300, 300);  // 3 x 3 rooms of 5 m, a 1 m door in the middle of each inner wall
  for (int k : {100, 200})
    for (int t = 0; t < 300; ++t)
      if (t % 100 < 40 || t % 100 >= 60) g.data[static_cast<size_t>(t) * 300 + k] = g.data[static_cast<size_t>(k) * 300 + t] = 100;
  fp::PlannerSettings exact = settings(), weighted = settings();
  exact.heuristic_weight = 1.0, weighted.heuristic_weight = 1.25;
  fp::WavefrontPlanner a(exact), b(weighted);
  const fp::Plan pa = a.plan(g, {1.0, 1.0}, {14.0, 14.0}), pb = b.plan(g, {1.0, 1.0}, {14.0, 14.0});
  ASSERT_TRUE(pa.ok() && pb.ok()) << pa.message << " / " << pb.message;
  std::printf("weight 1: %zu cells, %.2f m; weight 1.25: %zu cells, %.2f m\n", pa.expanded, pa.length, pb.expanded,
              pb.length);
  EXPECT_LT(pb.expanded * 10, pa.expanded * 8);  // both counts hold the same small pre-flood from the start
  EXPECT_LE(pb.length, pa.length * 1.05);
  EXPECT_TRUE(keepsClear(g, pb.path, 0.1 - 0.025));
  exact.heuristic_weight = 0.9;
  EXPECT_THROW(exact.validate(), fm::SettingsError);
}

TEST(OmplBackend, FindsAWayRoundAndRefusesTheImpossible) {
  auto g = grid(60, 40);
  wallX(g, 30, 0, 32);
  for (const char* backend : {"ompl_rrtconnect", "ompl_rrtstar"}) {
    fp::PlannerSettings s = settings();
    s.backend = backend;
    s.ompl_time_limit = 0.5;
    const fp::OmplPlanner p(s);
    const fp::Plan plan = p.plan(g, {0.5, 0.5}, {2.5, 0.5});
    ASSERT_TRUE(plan.ok()) << backend << ": " << plan.message;
    EXPECT_TRUE(keepsClear(g, plan.path, 0.1 - 0.025)) << backend;
    EXPECT_GT(plan.length, 3.0) << backend;
    EXPECT_EQ(p.plan(g, {0.5, 0.5}, {1.52, 0.5}).status, fp::PlanStatus::GoalInObstacle) << backend;
  }
  auto closed = grid(60, 40);
  wallX(closed, 30, 0, 40);
  fp::PlannerSettings s = settings();
  s.backend = "ompl_rrtconnect";
  s.ompl_time_limit = 0.2;
  EXPECT_EQ(fp::OmplPlanner(s).plan(closed, {0.5, 0.5}, {2.5, 0.5}).status, fp::PlanStatus::NoPath);
}

TEST(PathBlocked, ANewObstacleOnThePathIsNoticedOneBesideItIsNot) {
  auto g = grid(60, 40);
  fp::PlannerSettings s = settings();
  auto blocked = [&](const fm::OccupancyGridData& map, const std::vector<Eigen::Vector2d>& path) {
    fp::MapInflater inflater(s);
    inflater.setMap(map);
    return fp::pathBlocked(inflater.costmap(), path, s);
  };
  const std::vector<Eigen::Vector2d> path = {{0.5, 0.5}, {2.5, 0.5}};
  EXPECT_FALSE(blocked(g, path));
  auto beside = g;
  wallX(beside, 30, 30, 40);  // far above the path
  EXPECT_FALSE(blocked(beside, path));
  auto across = g;
  wallX(across, 30, 0, 20);
  EXPECT_TRUE(blocked(across, path));
  auto near_start = g;  // the robot sets off from beside an obstacle: not a reason to replan
  near_start.data[static_cast<size_t>(12) * 60 + 10] = 100;
  EXPECT_FALSE(blocked(near_start, {{0.5, 0.55}, {2.5, 0.55}}));
}

TEST(Wavefront, APlanAfterAMapUpdateEqualsOneOnTheWholeNewMap) {
  auto g = grid(200, 120);
  wallX(g, 100, 0, 90);
  fp::WavefrontPlanner live(settings());
  live.setMap(g);
  ASSERT_TRUE(live.plan({1.0, 1.0}, {9.0, 1.0}).ok());
  fleet_mapping::costmap::GridPatch patch{95, 85, 10, 35, std::vector<int8_t>(350, 0)};
  for (int y = 0; y < 35; ++y) patch.data[static_cast<size_t>(y) * 10 + 5] = 100;  // the gap at the top closes
  std::string why;
  ASSERT_TRUE(live.updateMap(patch, why)) << why;
  auto closed = g;
  wallX(closed, 100, 85, 120);
  fp::WavefrontPlanner fresh(settings());
  fresh.setMap(closed);
  EXPECT_EQ(live.searchGrid().costs(), fresh.searchGrid().costs());
  EXPECT_EQ(live.plan({1.0, 1.0}, {9.0, 1.0}).status, fp::PlanStatus::NoPath);
  EXPECT_FALSE(live.updateMap({190, 100, 20, 5, std::vector<int8_t>(100, 0)}, why));  // sticks out of the map
  EXPECT_NE(why.find("outside"), std::string::npos) << why;
  EXPECT_EQ(live.searchGrid().costs(), fresh.searchGrid().costs());
}

TEST(Wavefront, PlansOnARotatedMapInTheMapFrame) {
  auto g = grid(60, 40);
  wallX(g, 30, 0, 32);  // gap at the grid's top
  g.origin = {5.0, -1.0}, g.yaw = M_PI / 2;  // the grid's x runs along the map's +y
  fp::WavefrontPlanner p(settings());
  const Eigen::Vector2d start = g.centreOf({10, 10}), goal = g.centreOf({50, 10});
  const fp::Plan plan = p.plan(g, start, goal);
  ASSERT_TRUE(plan.ok()) << plan.message;
  EXPECT_GT(plan.length, 3.0);  // round the wall, as on the unrotated grid
  for (const auto& q : plan.path) {
    const Eigen::Vector2i c = g.cellOf(q);
    EXPECT_TRUE(g.inside(c.x(), c.y()));
  }
}

TEST(Wavefront, PlansOnAPublishedCostmapAndItsPatches) {
  auto g = grid(60, 40);
  fp::MapInflater inflater(settings());
  inflater.setMap(g);
  fp::WavefrontPlanner p(settings());
  p.setCostmap(inflater.costmap());
  ASSERT_TRUE(p.plan({0.5, 0.5}, {2.5, 0.5}).ok());
  // A wall across, as a costmap_updates patch of published values (100 lethal, 99 inscribed).
  fleet_mapping::costmap::GridPatch patch{29, 0, 3, 40, std::vector<int8_t>(120, 99)};
  for (int y = 0; y < 40; ++y) patch.data[static_cast<size_t>(y) * 3 + 1] = 100;
  std::string why;
  ASSERT_TRUE(p.updateCostmap(patch, why)) << why;
  EXPECT_EQ(p.plan({0.5, 0.5}, {2.5, 0.5}).status, fp::PlanStatus::NoPath);
  EXPECT_FALSE(p.updateCostmap({0, 0, 2, 2, {0, 0, 0}}, why));
}
