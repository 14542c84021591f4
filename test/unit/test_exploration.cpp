// Exploration cores: frontier detectors (wavefront baseline, RRT global and local), the filter and its information
// gain, travel distance over the map, and the assigner; on synthetic rooms and on Willow Garage's real map.
#include <gtest/gtest.h>

#include <fstream>

#include "fleet_mapping/common/map_file.h"
#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/exploration/frontier_assigner.h"
#include "fleet_mapping/exploration/frontier_filter.h"
#include "fleet_mapping/exploration/rrt_frontier_detector.h"
#include "fleet_mapping/exploration/wavefront_frontier_detector.h"

namespace fm = fleet_mapping;
namespace fe = fleet_mapping::exploration;

namespace {

// 10 m x 10 m at 5 cm with walls round it; x < known_to free, beyond unknown.
fm::OccupancyGridData room(double known_to) {
  fm::OccupancyGridData g;
  g.width = g.height = 200, g.resolution = 0.05;
  g.data.assign(g.cells(), -1);
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) {
      const bool wall = x < 2 || y < 2 || x >= 198 || y >= 198;
      if (wall) g.data[y * 200 + x] = 100;
      else if ((x + 0.5) * 0.05 < known_to) g.data[y * 200 + x] = 0;
    }
  return g;
}

void setRect(fm::OccupancyGridData& g, double x0, double y0, double x1, double y1, int8_t v) {
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const Eigen::Vector2d c = g.centreOf({x, y});
      if (c.x() >= x0 && c.x() < x1 && c.y() >= y0 && c.y() < y1) g.data[y * g.width + x] = v;
    }
}

bool unknownWithin(const fm::OccupancyGridData& g, const Eigen::Vector2d& p, double r) {
  const Eigen::Vector2i c = g.cellOf(p);
  const int n = static_cast<int>(std::ceil(r / g.resolution));
  for (int y = c.y() - n; y <= c.y() + n; ++y)
    for (int x = c.x() - n; x <= c.x() + n; ++x)
      if (g.inside(x, y) && g.at(x, y) < 0) return true;
  return false;
}

}  // namespace

TEST(WavefrontFrontiers, FindsTheReachableEdgeOfTheKnownOnly) {
  fm::OccupancyGridData g = room(5.0);
  setRect(g, 1.0, 1.0, 2.0, 2.0, -1);     // an unknown pocket inside the known half: a frontier too
  setRect(g, 3.0, 8.0, 3.1, 9.9, 100);    // a wall closing off a corner...
  setRect(g, 0.1, 8.0, 3.1, 8.1, 100);
  setRect(g, 0.5, 9.0, 1.0, 9.5, -1);     // ...with an unknown pocket in it, unreachable
  const auto f = fe::detectWavefrontFrontiers(g, {{2.5, 5.0}});
  int edge_cells = 0, pocket_cells = 0;
  for (const auto& piece : f) {
    EXPECT_LE(piece.cells, 30) << "long edges come in pieces";
    const bool on_edge = std::abs(piece.point.x() - 4.975) < 0.06;
    const bool by_pocket = (piece.point - Eigen::Vector2d(1.5, 1.5)).lpNorm<Eigen::Infinity>() < 0.6;
    EXPECT_TRUE(on_edge || by_pocket) << piece.point.transpose() << ": the closed-off pocket is not reachable";
    (on_edge ? edge_cells : pocket_cells) += piece.cells;
  }
  EXPECT_GT(edge_cells, 150);
  EXPECT_GT(pocket_cells, 40);
  EXPECT_TRUE(fe::detectWavefrontFrontiers(room(20.0), {{2.5, 5.0}}).empty()) << "all known: explored";
  EXPECT_TRUE(fe::detectWavefrontFrontiers(fm::OccupancyGridData{}, {{0, 0}}).empty()) << "no map";
}

TEST(RrtFrontiers, GlobalTreeFindsFrontiersAtTheEdgeAndStaysInFreeSpace) {
  const fm::OccupancyGridData g = room(5.0);
  fe::RrtFrontierDetector global;
  global.reset(g, {{2.5, 5.0}});
  EXPECT_GT(global.nodes(), 10u) << "seeded in the known free space too";
  const auto found = global.grow(g, 3000);
  ASSERT_GT(found.size(), 20u);
  for (const auto& p : found) {
    EXPECT_TRUE(fe::isFree(g.at(g.cellOf(p).x(), g.cellOf(p).y()))) << p.transpose();
    EXPECT_TRUE(unknownWithin(g, p, 0.1)) << "a frontier point is the last free point before unknown";
  }
  for (const auto& n : global.tree()) EXPECT_TRUE(fe::isFree(g.at(g.cellOf(n).x(), g.cellOf(n).y())));
  fe::RrtSettings local_settings;
  local_settings.reset_after_frontier = true;
  fe::RrtFrontierDetector local(local_settings);
  local.reset(g, {{2.5, 5.0}});
  EXPECT_EQ(local.nodes(), 1u);
  size_t frontiers = 0;
  for (int i = 0; i < 3000 && frontiers == 0; ++i) frontiers = local.grow(g, 1).size();
  EXPECT_EQ(frontiers, 1u);
  EXPECT_EQ(local.nodes(), 1u) << "the local tree starts again at its robot after a frontier";
  fe::RrtSettings bad;
  bad.eta = 0.0;
  EXPECT_THROW(fe::RrtFrontierDetector{bad}, fm::SettingsError);
}

// Willow Garage with everything farther than 8 m from a start unknown: both detectors find the edge.
TEST(RrtFrontiers, RealWillowPartlyKnownBothDetectorsFindItsEdge) {
  const std::string path = std::string(FM_SOURCE_DIR) + "/../shared/data/maps/willow/navigation_stage_willow-full-0.05.pgm";
  if (!std::ifstream(path)) GTEST_SKIP() << "SKIPPED: ../shared/data not present (" << path << ")";
  fm::MapImageRules rules;
  rules.resolution = 0.05;
  fm::OccupancyGridData g = fm::loadMapImage(path, rules);
  Eigen::Vector2d start(-1, -1);
  const auto standable = fe::standableCells(g, 0.5);
  for (int y = g.height / 2; y < g.height && start.x() < 0; ++y)
    for (int x = g.width / 2; x < g.width; ++x)
      if (standable[y * g.width + x] && fe::isFree(g.at(x, y))) {
        start = g.centreOf({x, y});
        break;
      }
  ASSERT_GE(start.x(), 0.0);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x)
      if ((g.centreOf({x, y}) - start).norm() > 8.0) g.data[y * g.width + x] = -1;
  const auto wave = fe::detectWavefrontFrontiers(g, {start});
  ASSERT_FALSE(wave.empty());
  fe::RrtFrontierDetector rrt;
  rrt.reset(g, {start});
  const auto found = rrt.grow(g, 5000);
  ASSERT_GT(found.size(), 10u);
  for (const auto& p : found) {
    EXPECT_LT((p - start).norm(), 8.1);
    EXPECT_TRUE(unknownWithin(g, p, 0.1));
  }
  const auto filtered = fe::filterFrontiers(g, found);
  EXPECT_FALSE(filtered.empty());
  std::printf("willow 8 m known: %zu wavefront frontiers, %zu rrt points -> %zu filtered, tree %zu nodes\n",
              wave.size(), found.size(), filtered.size(), rrt.nodes());
}

TEST(FrontierFilter, ClustersDropsKnownAndCrampedPointsAndMeasuresGain) {
  fm::OccupancyGridData g = room(5.0);
  setRect(g, 5.0, 0.1, 5.5, 0.45, 0);  // a small known bay in the unknown half, by the south wall: all cramped
  const std::vector<Eigen::Vector2d> points = {{4.95, 5.0}, {4.96, 5.2}, {4.97, 4.9},  // one cluster
                                               {2.0, 2.0},                              // known now
                                               {5.45, 0.3}};                            // too near the wall
  const auto f = fe::filterFrontiers(g, points);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NEAR(f[0].point.y(), 5.03, 0.2);
  // Facing a half-plane of unknown from its edge: the 60 degree sector of radius 3 m, 4.71 m2.
  EXPECT_NEAR(f[0].gain, M_PI * 9.0 / 6.0, 0.5);
  fm::OccupancyGridData pocket = room(20.0);
  setRect(pocket, 6.0, 6.0, 6.5, 6.5, -1);
  EXPECT_NEAR(fe::informationGain(pocket, {5.9, 6.25}, {}), 0.25, 0.1) << "a 0.5 m x 0.5 m pocket";
}

// A detector's point by a door's frame stands for the door: it moves along the frontier to where the robot fits;
// a door too narrow for the robot has no such place.
TEST(FrontierFilter, APointByADoorFrameMovesToTheDoorsClearPart) {
  auto doorway = [](double from, double to) {
    fm::OccupancyGridData g = room(5.0);
    setRect(g, 4.9, 0.1, 5.0, from, 100), setRect(g, 4.9, to, 5.0, 9.9, 100);  // a wall with a door into the unknown
    return g;
  };
  const auto wide = fe::filterFrontiers(doorway(4.2, 5.8), {{4.97, 4.35}});  // 1.6 m door, 0.15 m from its frame
  ASSERT_EQ(wide.size(), 1u);
  EXPECT_NEAR(wide[0].point.x(), 4.975, 0.05);
  EXPECT_GE(wide[0].point.y(), 4.2 + 0.45) << "clear of the frame by the robot's radius";
  EXPECT_LE(wide[0].point.y(), 5.8 - 0.45);
  EXPECT_TRUE(fe::filterFrontiers(doorway(4.6, 5.4), {{4.97, 4.75}}).empty()) << "a 0.8 m door for a 0.9 m robot";
}

TEST(TravelDistance, GoesRoundWallsNeverThroughThemOrCorners) {
  fm::OccupancyGridData g = room(10.0);
  setRect(g, 5.0, 0.0, 5.1, 8.0, 100);  // a wall from the south with a gap at the north
  const auto standable = fe::standableCells(g, 0.3);
  const fe::TravelDistance d(g, standable, {2.0, 2.0});
  const double around = d.to({8.0, 2.0});
  EXPECT_GT(around, 2.0 * std::hypot(3.05, 6.3) * 0.95) << "round the wall's end";
  EXPECT_LT(around, 2.0 * std::hypot(3.05, 6.3) * 1.15);
  EXPECT_EQ(d.to({5.05, 4.0}), fe::TravelDistance::kUnreachable) << "inside the wall";
  setRect(g, 5.0, 8.0, 5.1, 9.95, 100);  // closed
  const fe::TravelDistance closed(g, fe::standableCells(g, 0.3), {2.0, 2.0});
  EXPECT_EQ(closed.to({8.0, 2.0}), fe::TravelDistance::kUnreachable);
  fm::OccupancyGridData diag = room(10.0);  // two blocks touching at a corner: no way between them
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x)
      if ((x < 100) != (y < 100)) diag.data[y * 200 + x] = 100;
  const fe::TravelDistance corner(diag, fe::standableCells(diag, 0.0), {2.0, 2.0});
  EXPECT_EQ(corner.to({8.0, 8.0}), fe::TravelDistance::kUnreachable) << "through a corner";
}

TEST(FrontierAssigner, NearestByTravelOneRobotPerFrontierHysteresisAndBlacklist) {
  fm::OccupancyGridData g = room(10.0);
  setRect(g, 5.0, 0.0, 5.1, 8.0, 100);
  const auto standable = fe::standableCells(g, 0.3);
  const fe::TravelDistance from_a(g, standable, {2.0, 2.0}), from_b(g, standable, {8.0, 2.0});
  fe::Frontier west, east, beyond_wall;
  west.point = {2.0, 6.0}, east.point = {8.0, 6.0}, beyond_wall.point = {5.6, 2.0};
  west.gain = east.gain = beyond_wall.gain = 4.0;
  std::vector<fe::RobotPlan> robots = {{"a", {2.0, 2.0}, false, {}, &from_a}, {"b", {8.0, 2.0}, false, {}, &from_b}};
  fe::FrontierAssigner assigner;
  auto a = assigner.assign({west, east, beyond_wall}, robots, 0.0);
  ASSERT_TRUE(a[0].has_goal && a[1].has_goal);
  EXPECT_NEAR(a[0].frontier.point.x(), 2.0, 1e-9) << "robot a: 4 m away, not the one 3.6 m away in a straight line";
  EXPECT_NEAR(a[1].frontier.point.x(), 5.6, 1e-9) << "robot b: the one beside it";
  a = assigner.assign({west}, robots, 0.0);
  EXPECT_EQ(a[0].has_goal + a[1].has_goal, 1) << "one frontier, one robot";
  robots[0].has_goal = true, robots[0].goal = {2.0, 6.0};  // a keeps its goal over a slightly better one
  fe::Frontier better = west;
  better.point = {2.0, 4.0}, better.gain = 4.0;
  a = assigner.assign({west, better}, {robots[0]}, 0.0);
  EXPECT_TRUE(a[0].kept);
  better.gain = 20.0;  // clearly better
  a = assigner.assign({west, better}, {robots[0]}, 0.0);
  EXPECT_FALSE(a[0].kept);
  EXPECT_NEAR(a[0].frontier.point.y(), 4.0, 1e-9);
  assigner.blacklist({2.0, 4.0}, 0.0);
  a = assigner.assign({west, better}, {robots[0]}, 10.0);
  EXPECT_NEAR(a[0].frontier.point.y(), 6.0, 1e-9) << "the failed goal is not given again";
  a = assigner.assign({west, better}, {robots[0]}, 200.0);
  EXPECT_NEAR(a[0].frontier.point.y(), 4.0, 1e-9) << "the blacklist expires";
}
