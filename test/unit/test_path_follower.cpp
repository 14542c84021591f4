#include <gtest/gtest.h>

#include <cmath>

#include "fleet_mapping/planning/path_follower.h"
#include "fleet_mapping/sim/tracked_base.h"

namespace fp = fleet_mapping::planning;
namespace fs = fleet_mapping::sim;

namespace {
// Drives the simulated tracked base (slip on) with the follower until done or out of time.
fleet_mapping::Pose2D drive(fp::PathFollower& f, fleet_mapping::Pose2D start, double seconds, double* closest_wall = nullptr) {
  fs::TrackedBaseSettings b;
  b.track_width = 0.4;
  fs::TrackedBase base(b, start);
  for (double t = 0.0; t < seconds; t += 0.05) {
    const fp::FollowCommand c = f.step(base.pose());
    if (c.done) break;
    for (int k = 0; k < 5; ++k) base.step(0.01, c.left, c.right);
    if (closest_wall) *closest_wall = std::min(*closest_wall, std::abs(base.pose().y - 1.0));
  }
  return base.pose();
}
}  // namespace

TEST(PathFollower, DrivesAnLShapedPathAndStopsAtTheGoal) {
  fp::PathFollower f{fp::FollowerSettings{}};
  f.setPath({{0, 0}, {2, 0}, {2, 2}});
  const auto end = drive(f, {0, 0, 0}, 60.0);
  EXPECT_LT(std::hypot(end.x - 2.0, end.y - 2.0), 0.1);
  EXPECT_TRUE(f.step(end).done);
}

TEST(PathFollower, TurnsInPlaceWhenThePathIsBehind) {
  fp::PathFollower f{fp::FollowerSettings{}};
  f.setPath({{0, 0}, {-2, 0}});
  const fp::FollowCommand c = f.step({0, 0, 0});
  EXPECT_DOUBLE_EQ(c.linear, 0.0);
  EXPECT_NE(c.angular, 0.0);
  EXPECT_NEAR(c.left, -c.right, 1e-12);
  const auto end = drive(f, {0, 0, 0}, 60.0);
  EXPECT_LT(std::hypot(end.x + 2.0, end.y), 0.1);
}

TEST(PathFollower, TrackSpeedsAreCappedAndNoPathMeansStop) {
  fp::FollowerSettings s;
  s.max_linear = 2.0;
  s.max_track_speed = 0.4;
  fp::PathFollower f(s);
  f.setPath({{0, 0}, {5, 1}});
  const fp::FollowCommand c = f.step({0, 0, 0.5});
  EXPECT_LE(std::max(std::abs(c.left), std::abs(c.right)), 0.4 + 1e-12);
  fp::PathFollower none{fp::FollowerSettings{}};
  const fp::FollowCommand stop = none.step({0, 0, 0});
  EXPECT_TRUE(stop.done);
  EXPECT_DOUBLE_EQ(stop.left, 0.0);
}

TEST(PathFollower, StaysNearAStraightPathItStartsBesideOf) {
  fp::PathFollower f{fp::FollowerSettings{}};
  f.setPath({{0, 0.2}, {4, 0.2}});
  double closest = 1e9;  // distance to a wall at y = 1.0
  const auto end = drive(f, {0, 0, 0}, 60.0, &closest);
  EXPECT_LT(std::hypot(end.x - 4.0, end.y - 0.2), 0.1);
  EXPECT_GT(closest, 0.6);  // never wandered more than 0.2 m off towards the wall
}
