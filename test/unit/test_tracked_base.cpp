#include <gtest/gtest.h>

#include <cmath>

#include "fleet_mapping/sim/route.h"
#include "fleet_mapping/sim/tracked_base.h"
#include "fleet_mapping/sim/wheel_odometry.h"

namespace fs = fleet_mapping::sim;

namespace {
fs::TrackedBaseSettings ideal() {
  fs::TrackedBaseSettings s;
  s.track_width = 0.4;
  s.max_track_accel = 1e6;  // speed changes at once
  s.longitudinal_slip = 0.0;
  s.turn_slip = 1.0;
  return s;
}

void drive(fs::TrackedBase& b, double left, double right, double seconds, fs::WheelOdometry* odom = nullptr) {
  const double dt = 0.01;
  for (int i = 0; i < static_cast<int>(std::lround(seconds / dt)); ++i) {
    b.step(dt, left, right);
    if (odom) odom->update(b.leftSpeed() * dt, b.rightSpeed() * dt);
  }
}
}  // namespace

TEST(TrackedBase, StraightLineCoversSpeedTimesTime) {
  fs::TrackedBase b(ideal());
  drive(b, 0.5, 0.5, 2.0);
  EXPECT_NEAR(b.pose().x, 1.0, 1e-9);
  EXPECT_NEAR(b.pose().y, 0.0, 1e-9);
  EXPECT_NEAR(b.pose().yaw, 0.0, 1e-12);
}

TEST(TrackedBase, TurnInPlaceRotatesWithoutTranslating) {
  fs::TrackedBase b(ideal());
  drive(b, -0.2, 0.2, 1.0);  // yaw rate = 0.4 / 0.4 = 1 rad/s
  EXPECT_NEAR(b.pose().yaw, 1.0, 1e-9);
  EXPECT_NEAR(std::hypot(b.pose().x, b.pose().y), 0.0, 1e-9);
}

TEST(TrackedBase, SkidMakesTurnsSlowerAndSlipShortensStraights) {
  fs::TrackedBaseSettings s = ideal();
  s.turn_slip = 1.25;
  s.longitudinal_slip = 0.05;
  fs::TrackedBase turn(s), straight(s);
  drive(turn, -0.2, 0.2, 1.0);
  drive(straight, 0.5, 0.5, 2.0);
  EXPECT_NEAR(turn.pose().yaw, 0.95 / 1.25, 1e-9);
  EXPECT_NEAR(straight.pose().x, 0.95, 1e-9);
}

TEST(TrackedBase, CommandsAreCappedAndAccelerationLimited) {
  fs::TrackedBaseSettings s = ideal();
  s.max_track_speed = 0.8;
  s.max_track_accel = 1.0;
  fs::TrackedBase b(s);
  drive(b, 5.0, 5.0, 0.5);
  EXPECT_NEAR(b.leftSpeed(), 0.5, 1e-9);  // still accelerating at 1 m/s^2
  drive(b, 5.0, 5.0, 1.0);
  EXPECT_NEAR(b.leftSpeed(), 0.8, 1e-9);  // capped
}

TEST(TrackedBase, ArcMatchesTheCircleItDrives) {
  fs::TrackedBase b(ideal());
  const double w = M_PI / 4, dv = 0.5 * w * 0.4;  // yaw rate pi/4 rad/s: half a circle in 4 s
  drive(b, 0.4 - dv, 0.4 + dv, 4.0);              // radius v / w = 0.4 / (pi / 4)
  EXPECT_NEAR(b.pose().x, 0.0, 1e-6);
  EXPECT_NEAR(b.pose().y, 2.0 * 0.4 / w, 1e-6);
  EXPECT_NEAR(std::abs(b.pose().yaw), M_PI, 1e-6);
}

TEST(WheelOdometry, WithoutSlipOrDriftItIsTheTruth) {
  fs::TrackedBase b(ideal());
  fs::WheelOdometry odom(0.4, {}, 1);
  drive(b, 0.3, 0.5, 3.0, &odom);
  drive(b, -0.2, 0.2, 1.0, &odom);
  EXPECT_NEAR(odom.pose().x, b.pose().x, 1e-9);
  EXPECT_NEAR(odom.pose().y, b.pose().y, 1e-9);
  EXPECT_NEAR(odom.pose().yaw, b.pose().yaw, 1e-9);
}

TEST(WheelOdometry, SkidSteeringMakesOdometryOverestimateTurns) {
  fs::TrackedBaseSettings s = ideal();
  s.turn_slip = 1.25;
  fs::TrackedBase b(s);
  fs::WheelOdometry odom(0.4, {}, 1);
  drive(b, -0.2, 0.2, 1.0, &odom);
  EXPECT_NEAR(odom.pose().yaw, 1.0, 1e-9);
  EXPECT_NEAR(b.pose().yaw, 0.8, 1e-9);
}

TEST(WheelOdometry, ConfiguredDriftAccumulatesAndIsDeterministic) {
  fs::OdometryDriftSettings d;
  d.scale_error_left = 0.02;
  d.yaw_bias_per_metre = 0.01;
  d.noise_per_sqrt_metre = 0.01;
  fs::TrackedBase b(ideal());
  fs::WheelOdometry a(0.4, d, 5), same(0.4, d, 5);
  for (int i = 0; i < 500; ++i) {
    b.step(0.01, 0.5, 0.5);
    a.update(0.005, 0.005);
    same.update(0.005, 0.005);
  }
  EXPECT_GT(std::hypot(a.pose().x - b.pose().x, a.pose().y - b.pose().y), 0.005);
  EXPECT_DOUBLE_EQ(a.pose().x, same.pose().x);
  EXPECT_DOUBLE_EQ(a.pose().yaw, same.pose().yaw);
}

TEST(Route, SegmentsPlayInOrderThenStop) {
  const fs::Route r = fs::Route::fromFlat({0.3, 0.3, 2.0, -0.2, 0.2, 1.0});
  double l, rr;
  EXPECT_TRUE(r.commandAt(1.0, l, rr));
  EXPECT_DOUBLE_EQ(l, 0.3);
  EXPECT_TRUE(r.commandAt(2.5, l, rr));
  EXPECT_DOUBLE_EQ(l, -0.2);
  EXPECT_FALSE(r.commandAt(3.5, l, rr));
  EXPECT_DOUBLE_EQ(rr, 0.0);
  EXPECT_DOUBLE_EQ(r.duration(), 3.0);
  EXPECT_THROW(fs::Route::fromFlat({0.3, 0.3}), std::invalid_argument);
  EXPECT_THROW(fs::Route::fromFlat({0.3, 0.3, -1.0}), std::invalid_argument);
}
