#include <gtest/gtest.h>

#include <cmath>

#include "fleet_mapping/sim/grid_walls.h"
#include "fleet_mapping/sim/prism.h"

using fleet_mapping::sim::GridWalls;
using fleet_mapping::sim::intersect;
using fleet_mapping::sim::Prism;

TEST(Prism, BoxFootprintIntervalAlongX) {
  const Prism b = Prism::box({5, 0}, {2, 1}, 0.0, 0, 1, "b");
  double t0, t1;
  ASSERT_TRUE(b.footprintInterval({0, 0}, {1, 0}, t0, t1));
  EXPECT_NEAR(t0, 4.0, 1e-12);
  EXPECT_NEAR(t1, 6.0, 1e-12);
  EXPECT_FALSE(b.footprintInterval({0, 2}, {1, 0}, t0, t1));
}

TEST(Prism, RotatedBoxIsHitOnItsDiagonal) {
  const Prism b = Prism::box({5, 0}, {2, 2}, M_PI / 4, 0, 1, "b");  // a diamond: corner at x = 5 - sqrt(2)
  double t0, t1;
  ASSERT_TRUE(b.footprintInterval({0, 0}, {1, 0}, t0, t1));
  EXPECT_NEAR(t0, 5.0 - std::sqrt(2.0), 1e-9);
  EXPECT_TRUE(b.containsXY({5.0 + 1.3, 0.0}));
  EXPECT_FALSE(b.containsXY({5.9, 0.9}));
}

TEST(Prism, CylinderIntervalIsTheChord) {
  const Prism c = Prism::cylinder({3, 0}, 1.0, 0, 2, "c");
  double t0, t1;
  ASSERT_TRUE(c.footprintInterval({0, 0.6}, {1, 0}, t0, t1));
  EXPECT_NEAR(t0, 3.0 - 0.8, 1e-12);
  EXPECT_NEAR(t1, 3.0 + 0.8, 1e-12);
}

TEST(Prism, RayPassesUnderATableTopAndHitsItFromBelowWhenRising) {
  const Prism top = Prism::box({3, 0}, {2, 2}, 0.0, 0.71, 0.75, "top");
  double t;
  EXPECT_FALSE(intersect(top, {0, 0, 0.2}, {1, 0, 0}, t));  // level ray at 0.2 m passes under
  ASSERT_TRUE(intersect(top, {0, 0, 0.2}, {1, 0, 0.2}, t));  // rising ray meets the underside
  EXPECT_NEAR(0.2 + 0.2 * t, 0.71, 1e-9);
  EXPECT_GE(t, 2.0);
}

TEST(Prism, RayFromAboveHitsTheTopFace) {
  const Prism box = Prism::box({0, 0}, {1, 1}, 0.0, 0.0, 0.5, "box");
  double t;
  ASSERT_TRUE(intersect(box, {0, 0, 2.0}, {0, 0, -1}, t));
  EXPECT_NEAR(t, 1.5, 1e-12);
}

TEST(Prism, BehindTheOriginIsNotAHit) {
  const Prism box = Prism::box({-3, 0}, {1, 1}, 0.0, 0.0, 2.0, "box");
  double t;
  EXPECT_FALSE(intersect(box, {0, 0, 1}, {1, 0, 0}, t));
}

TEST(GridWalls, RayMeetsTheFirstOccupiedRun) {
  std::vector<uint8_t> occ(10 * 10, 0);
  for (int y = 0; y < 10; ++y) occ[y * 10 + 6] = occ[y * 10 + 7] = 1;  // a wall 2 cells thick at x 0.6..0.8
  const GridWalls g(10, 10, 0.1, {0, 0}, 2.0, occ);
  std::vector<std::pair<double, double>> runs;
  g.visitRuns({0.05, 0.55}, {1, 0}, 5.0, [&](double a, double b) { return runs.emplace_back(a, b), true; });
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_NEAR(runs[0].first, 0.55, 1e-9);
  EXPECT_NEAR(runs[0].second, 0.75, 1e-9);
  double t;
  ASSERT_TRUE(g.intersect({0.05, 0.55, 1.0}, {1, 0, 0}, 5.0, t));
  EXPECT_NEAR(t, 0.55, 1e-9);
  EXPECT_FALSE(g.intersect({0.05, 0.55, 3.0}, {1, 0, 0}, 5.0, t));  // above the wall
}
