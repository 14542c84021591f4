#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "fleet_mapping/planning/path_follower.h"
#include "fleet_mapping/sim/tracked_base.h"

namespace fm = fleet_mapping;
namespace fp = fleet_mapping::planning;
namespace fs = fleet_mapping::sim;

namespace {

struct Drive {
  fm::Pose2D end;
  fp::FollowCommand last;
  double worst_offset = 0.0;  // furthest the base got from the path polyline, m
};

double distanceToPolyline(const fm::Pose2D& p, const std::vector<Eigen::Vector2d>& path) {
  double best = 1e9;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d a = path[i], ab = path[i + 1] - a, q(p.x, p.y);
    const double t = std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * ab - q).norm());
  }
  return best;
}

// Drives the simulated tracked base (slip on) with the follower until done or out of time; `blocked`
// refuses base poses (an obstacle the follower does not know about).
Drive drive(fp::PathFollower& f, const std::vector<Eigen::Vector2d>& path, fm::Pose2D start, double seconds,
            const std::function<bool(const fm::Pose2D&)>& blocked = nullptr) {
  fs::TrackedBaseSettings b;
  b.track_width = 0.4;
  fs::TrackedBase base(b, start);
  Drive d;
  for (double t = 0.0; t < seconds; t += 0.05) {
    d.last = f.step(base.pose(), t);
    if (d.last.done) break;
    for (int k = 0; k < 5; ++k) {
      const fm::Pose2D before = base.pose();
      base.step(0.01, d.last.left, d.last.right);
      if (blocked && blocked(base.pose())) base.setPose(before), base.stop();
    }
    d.worst_offset = std::max(d.worst_offset, distanceToPolyline(base.pose(), path));
  }
  d.end = base.pose();
  return d;
}

Drive follow(const std::vector<Eigen::Vector2d>& path, fm::Pose2D start, double seconds = 60.0,
             fp::FollowerSettings s = {}) {
  fp::PathFollower f(s);
  f.setPath(path);
  return drive(f, path, start, seconds);
}

}  // namespace

TEST(PathFollower, DrivesAnLShapedPathWithoutCuttingTheCornerAndStopsAtTheGoal) {
  const std::vector<Eigen::Vector2d> path{{0, 0}, {2, 0}, {2, 2}};
  const Drive d = follow(path, {0, 0, 0});
  EXPECT_TRUE(d.last.done);
  EXPECT_EQ(d.last.status, "at the goal");
  EXPECT_LT(std::hypot(d.end.x - 2.0, d.end.y - 2.0), 0.1);
  EXPECT_LT(d.worst_offset, 0.06);
  std::printf("corner: worst offset %.3f m\n", d.worst_offset);
  fp::FollowerSettings pure;
  pure.corner_cut = 10.0;  // plain look-ahead, the baseline: it cuts the corner
  const double baseline = follow(path, {0, 0, 0}, 60.0, pure).worst_offset;
  std::printf("corner: plain look-ahead %.3f m\n", baseline);
  EXPECT_GT(baseline, d.worst_offset + 0.015);
}

TEST(PathFollower, TurnsInPlaceWhenThePathIsBehind) {
  fp::PathFollower f{fp::FollowerSettings{}};
  f.setPath({{0, 0}, {-2, 0}});
  const fp::FollowCommand c = f.step({0, 0, 0}, 0.0);
  EXPECT_DOUBLE_EQ(c.linear, 0.0);
  EXPECT_NE(c.angular, 0.0);
  EXPECT_NEAR(c.left, -c.right, 1e-12);
  const Drive d = follow({{0, 0}, {-2, 0}}, {0, 0, 0});
  EXPECT_LT(std::hypot(d.end.x + 2.0, d.end.y), 0.1);
}

TEST(PathFollower, FacesTheNewPathBeforeDrivingButNotAfterAReplan) {
  fp::PathFollower f{fp::FollowerSettings{}};
  f.setPath({{0, 0}, {3, 1.2}});  // 0.38 rad to the left: below turn_in_place_angle, above align_angle
  fp::FollowCommand c = f.step({0, 0, 0}, 0.0);
  EXPECT_DOUBLE_EQ(c.linear, 0.0);
  EXPECT_GT(c.angular, 0.0);
  EXPECT_EQ(c.status, "turning to face the path");
  f.step({0, 0, 0.3}, 0.1);      // now facing it: following
  f.setPath({{0, 0}, {3, 1.2}});  // a replan towards the same goal
  c = f.step({0, 0, 0.1}, 0.2);   // 0.28 rad off: it keeps driving
  EXPECT_GT(c.linear, 0.0);
}

TEST(PathFollower, TrackSpeedsAreCappedAndNoPathMeansStop) {
  fp::FollowerSettings s;
  s.max_linear = 2.0;
  s.max_track_speed = 0.4;
  fp::PathFollower f(s);
  f.setPath({{0, 0}, {5, 1}});
  const fp::FollowCommand c = f.step({0, 0, 0.5}, 0.0);
  EXPECT_LE(std::max(std::abs(c.left), std::abs(c.right)), 0.4 + 1e-12);
  fp::PathFollower none{fp::FollowerSettings{}};
  const fp::FollowCommand stop = none.step({0, 0, 0}, 0.0);
  EXPECT_TRUE(stop.done);
  EXPECT_DOUBLE_EQ(stop.left, 0.0);
}

TEST(PathFollower, StaysNearAStraightPathItStartsBesideOf) {
  const Drive d = follow({{0, 0.2}, {4, 0.2}}, {0, 0, 0});
  EXPECT_LT(std::hypot(d.end.x - 4.0, d.end.y - 0.2), 0.1);
  EXPECT_LT(d.worst_offset, 0.4);  // from 0.2 m off, it never wandered more than 0.2 m further
}

TEST(PathFollower, AStalledRobotBacksOffRetriesThenGivesUp) {
  fp::FollowerSettings s;
  s.max_recoveries = 2;
  fp::PathFollower f(s);
  const std::vector<Eigen::Vector2d> path{{0, 0}, {3, 0}};
  f.setPath(path);
  bool reversed = false;
  const Drive d = drive(f, path, {0, 0, 0}, 120.0, [&](const fm::Pose2D& p) { return p.x > 1.0; });
  EXPECT_TRUE(d.last.done);
  EXPECT_EQ(d.last.status.rfind("stuck", 0), 0u) << d.last.status;
  EXPECT_EQ(f.recoveries(), 3);
  EXPECT_LT(d.end.x, 1.0 + 1e-9);
  f.setPath(path);  // the planner's periodic replan to the same goal: still given up
  EXPECT_TRUE(f.step(d.end, 200.0).done);
  f.setPath({{0, 0}, {0, 3}});  // a new goal starts again
  EXPECT_FALSE(f.step(d.end, 201.0).done);
  // And it reverses when stalled: 2 s pushing against the obstacle, then a negative speed.
  fp::PathFollower g(s);
  g.setPath(path);
  for (double t = 0.0; t < 5.0 && !reversed; t += 0.05) reversed = g.step({1.0, 0, 0}, t).linear < 0.0;
  EXPECT_TRUE(reversed);
}

// Found in bench_exploration: a robot with a bin behind it and a table corner ahead reversed into the bin, turned
// into it, and looped stall -> back off -> align for 800 s. When reversing is refused too it eases forward.
TEST(PathFollower, PinnedFromBehindItEasesForwardInsteadOfReversing) {
  fp::FollowerSettings s;
  fp::PathFollower f(s);
  const std::vector<Eigen::Vector2d> path{{0, 0}, {0, 3}};  // to the left: it must turn, and turning is refused
  f.setPath(path);
  bool eased = false;
  const fm::Pose2D pinned{0.0, 0.0, 0.0};
  for (double t = 0.0; t < 20.0 && !eased; t += 0.05) {
    const fp::FollowCommand c = f.step(pinned, t);  // nothing it commands moves it
    eased = c.linear > 0.0 && c.status.find("easing forward") != std::string::npos;
  }
  EXPECT_TRUE(eased) << "it only ever reversed";
  // Free to reverse: it backs off as before (the stalled-robot test above drives that case).
}

TEST(PathFollower, SettingsAreValidated) {
  fp::FollowerSettings s;
  s.align_angle = 1.0;  // more than turn_in_place_angle
  EXPECT_THROW(fp::PathFollower{s}, std::exception);
  s = {};
  s.stall.min_travel = 0.0;
  EXPECT_THROW(fp::PathFollower{s}, std::exception);
}

// A goal pose's heading (exploration faces its frontier): at the goal the robot turns on the spot to it.
TEST(PathFollower, AFinalHeadingIsReachedOnTheSpotAtTheGoal) {
  fp::PathFollower f{fp::FollowerSettings{}};
  const std::vector<Eigen::Vector2d> path{{0, 0}, {2, 0}};
  f.setPath(path, M_PI / 2);
  const Drive d = drive(f, path, {0, 0, 0}, 60.0);
  ASSERT_TRUE(d.last.done);
  EXPECT_EQ(d.last.status, "at the goal");
  EXPECT_LT(std::hypot(d.end.x - 2.0, d.end.y), 0.12);
  EXPECT_LT(std::abs(fm::wrapAngle(d.end.yaw - M_PI / 2)), 0.15 + 1e-9) << d.end.yaw;
  fp::PathFollower g{fp::FollowerSettings{}};  // without one it stops facing along its path
  g.setPath(path);
  EXPECT_LT(std::abs(drive(g, path, {0, 0, 0}, 60.0).end.yaw), 0.5);
}
