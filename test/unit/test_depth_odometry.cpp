// Depth odometry: the track-command motion model, and the odometry against the simulator (a drive with the
// wheels' drift as the baseline, a blank view it must call lost and recover from, a flat wall it must call
// degenerate), plus the inputs it must refuse.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/eval/map_rotation.h"
#include "fleet_mapping/eval/mapping_run.h"
#include "fleet_mapping/mapping/depth_odometry.h"
#include "fleet_mapping/robot/robot_model.h"
#include "fleet_mapping/sim/sim_params.h"
#include "helpers/sim_helpers.h"

namespace fe = fleet_mapping::eval;
namespace fmap = fleet_mapping::mapping;
namespace fs = fleet_mapping::sim;
using fleet_mapping::Pose2D;

namespace {

fmap::TrackMotionSettings motion() {
  fmap::TrackMotionSettings s;
  s.track_width = 0.4, s.turn_slip = 1.25, s.longitudinal_slip = 0.0, s.max_track_accel = 0.0;
  return s;
}

fleet_mapping::robot::RobotModel robotModel() {
  return fleet_mapping::robot::parseRobotModel(fm_test::readFile(fm_test::sourcePath("urdf/tracked_robot.urdf")));
}

// Camera frames of a robot standing at `at` in a world.
struct StandingRobot {
  explicit StandingRobot(const fs::World& world, const Pose2D& at) : sim(world, fs::SimSettings{}), r(sim.addRobot("robot1", robotModel(), at)) {}
  std::vector<Eigen::Vector3f> frame() { return fleet_mapping::depthToPoints(sim.renderCamera(r), sim.camera().intrinsics()); }
  fs::Simulation sim;
  size_t r;
};

}  // namespace

TEST(TrackMotion, StraightTurnAndArc) {
  const Pose2D straight = fmap::trackMotion(0.3, 0.3, 2.0, motion());
  EXPECT_NEAR(straight.x, 0.6, 1e-12);
  EXPECT_NEAR(straight.yaw, 0.0, 1e-12);
  // On the spot: yaw rate (vr - vl) / (width * turn_slip) = 0.4 / 0.5.
  const Pose2D spin = fmap::trackMotion(-0.2, 0.2, 1.0, motion());
  EXPECT_NEAR(spin.yaw, 0.8, 1e-12);
  EXPECT_NEAR(std::hypot(spin.x, spin.y), 0.0, 1e-12);
  // Each track slips on the ground in a turn as it does going straight (as the simulator's base).
  fmap::TrackMotionSettings slipping = motion();
  slipping.longitudinal_slip = 0.03;
  EXPECT_NEAR(fmap::trackMotion(-0.2, 0.2, 1.0, slipping).yaw, 0.8 * 0.97, 1e-12);
  // A quarter of a circle of radius v / w ends at (R, R).
  const double w = 0.1 / 0.5, R = 0.25 / w;
  const Pose2D arc = fmap::trackMotion(0.2, 0.3, M_PI / 2 / w, motion());
  EXPECT_NEAR(arc.x, R, 1e-9);
  EXPECT_NEAR(arc.y, R, 1e-9);
  EXPECT_NEAR(arc.yaw, M_PI / 2, 1e-9);
}

TEST(CommandedMotion, RampsToTheCommandAndStopsWhenItIsStale) {
  fmap::TrackMotionSettings s = motion();
  s.max_track_accel = 2.0;
  fmap::CommandedMotion c(s, 0.5);
  EXPECT_NEAR(c.takeUntil(5.0).x, 0.0, 1e-12);  // nothing before the first command
  for (int k = 0; k < 20; ++k) c.command(10.0 + 0.05 * k, 0.4, 0.4);  // 1 s of 0.4 m/s from standstill
  // 0.2 s of ramp lose 0.5 * 0.4 * 0.2 = 0.04 m against 0.4 m at once.
  EXPECT_NEAR(c.takeUntil(11.0).x, 0.36, 1e-3);
  // The last command (at 10.95) goes stale at 11.45: the tracks then ramp down from 0.4 m/s (0.04 m more).
  EXPECT_NEAR(c.takeUntil(20.0).x, 0.45 * 0.4 + 0.04, 1e-3);
  EXPECT_NEAR(c.takeUntil(30.0).x, 0.0, 1e-12);
}

TEST(DepthOdometryInSim, BeatsDriftingWheelsOnAShortDrive) {
  // The demo route's first 12 s (down room 1, a left turn) with the drift of config/sim.yaml: odometry from the
  // depth camera and the track commands alone ends nearer the truth than the drifting wheels, and never loses track.
  fe::MappingRunOptions o;
  o.urdf_xml = fm_test::readFile(fm_test::sourcePath("urdf/tracked_robot.urdf"));
  o.sim = fs::readSimSettings(fleet_mapping::YamlParamSource::fromFile(fm_test::sourcePath("config/sim.yaml")));
  o.route = fs::Route({{0.4, 0.4, 9.0}, {-0.2, 0.2, 2.0}, {0.3, 0.3, 1.0}});
  o.matcher.enabled = false;  // the odometry alone, not the mapper's correction
  const fs::World world = fs::loadWorldFile(fm_test::sourcePath("config/worlds/office.yaml"));
  const fe::MappingRunResult wheels = fe::runMappingInSim(world, o);
  o.depth_odometry = true;
  fe::MappingRunResult depth = fe::runMappingInSim(world, o);
  std::printf("wheels: %.3f m; depth odometry: %.3f m, %.2f ms per frame\n", wheels.odom_position_error,
              depth.odom_position_error, depth.odometry_ms_median);
  ASSERT_GT(wheels.odom_position_error, 0.1) << "the wheels must drift for the comparison to mean anything";
  EXPECT_LE(depth.odom_position_error, 0.5 * wheels.odom_position_error);
  for (const auto& kv : depth.odometry_states) std::printf("  %s: %zu frames\n", kv.first.c_str(), kv.second);
  EXPECT_EQ(depth.odometry_states.count("lost"), 0u);
  EXPECT_LE(depth.odometry_states["coasting"], depth.frames / 20);  // degenerate (looking down the room) is fine
}

// Frames of a blank view after five good ones at `start`: the states they get.
std::vector<fmap::OdometryState> goBlank(fmap::DepthOdometry& odometry, StandingRobot& robot, int blank_frames, double& t) {
  const std::vector<Eigen::Vector3f> seen = robot.frame(), blank;  // blank: nothing in view
  for (int k = 0; k < 5; ++k) EXPECT_EQ(odometry.update(fleet_mapping::PointView::of(seen), t += 0.1, {}).state, fmap::OdometryState::kTracking);
  std::vector<fmap::OdometryState> states;
  for (int k = 0; k < blank_frames; ++k) states.push_back(odometry.update(fleet_mapping::PointView::of(blank), t += 0.1, {}).state);
  return states;
}

TEST(DepthOdometryInSim, CallsABlankViewLostAndFindsItsPlaceAgainInItsLocalMap) {
  const fs::World world = fs::loadWorldFile(fm_test::sourcePath("config/worlds/office.yaml"));
  const Pose2D start{2.0, 2.0, -2.356}, carried{2.0, 2.0, -2.356 + 0.26};  // facing room 1's corner; then 15 deg left
  StandingRobot robot(world, start);
  fmap::DepthOdometrySettings s;
  fmap::DepthOdometry odometry(s, robotModel().base_T_camera);
  double t = 0.0;
  const std::vector<fmap::OdometryState> states = goBlank(odometry, robot, s.lost_after + 3, t);
  EXPECT_EQ(states[0], fmap::OdometryState::kCoasting);
  EXPECT_EQ(states[s.lost_after - 1], fmap::OdometryState::kLost);
  EXPECT_EQ(states.back(), fmap::OdometryState::kLost);
  // Meanwhile it turned on the spot with no command (as a turn into open space that the commands misjudge): the
  // kept local map, searched wide, puts it where it really is.
  StandingRobot moved(world, carried);
  const fmap::OdometryEstimate back = odometry.update(fleet_mapping::PointView::of(moved.frame()), t += 0.1, {});
  EXPECT_TRUE(back.match.ok) << back.why << " score " << back.match.score;
  EXPECT_NE(back.state, fmap::OdometryState::kLost);
  const Pose2D truth = fleet_mapping::compose(fleet_mapping::inverse(start), carried);
  EXPECT_LT(std::hypot(back.pose.x - truth.x, back.pose.y - truth.y), 0.10)  // the local map is one view: it slides
      << "at (" << back.pose.x << ", " << back.pose.y << ", " << back.pose.yaw << "), truth (" << truth.x << ", " << truth.y << ", " << truth.yaw << ")";
  EXPECT_LT(std::abs(fleet_mapping::wrapAngle(back.pose.yaw - truth.yaw)), 0.5 * M_PI / 180.0);
  EXPECT_EQ(odometry.localMapsStarted(), 1u) << "found again in the map it had: no new one";
}

TEST(DepthOdometryInSim, BlindAgainstAWallItTurnsWithTheCommandsButDoesNotDriveOn) {
  // Five good frames, then frames in which no pixel is valid (the camera against a wall nearer than it measures)
  // while the commands still drive forward 0.1 m and turn 0.01 rad a frame: held, the pose turns but stays put, and
  // after blind_turn_time (1 s) it stops turning too; with blind_holds_position off it runs on through the wall. An
  // empty cloud (nothing sent) is not blind.
  const fs::World world = fs::loadWorldFile(fm_test::sourcePath("config/worlds/office.yaml"));
  for (bool hold : {true, false}) {
    StandingRobot robot(world, {1.5, 3.0, 0.0});
    fmap::DepthOdometrySettings s;
    s.blind_holds_position = hold;
    fmap::DepthOdometry odometry(s, robotModel().base_T_camera);
    double t = 0.0;
    const std::vector<Eigen::Vector3f> seen = robot.frame(), nan(640 * 480, Eigen::Vector3f::Constant(NAN));
    for (int k = 0; k < 5; ++k) odometry.update(fleet_mapping::PointView::of(seen), t += 0.1, {});
    const Pose2D start = odometry.pose();
    fmap::OdometryEstimate e;
    for (int k = 0; k < 10; ++k) e = odometry.update(fleet_mapping::PointView::of(nan), t += 0.1, {0.1, 0.0, 0.01});
    EXPECT_EQ(e.blind, hold);
    EXPECT_NEAR(std::hypot(e.pose.x - start.x, e.pose.y - start.y), hold ? 0.0 : 1.0, 0.02) << "hold " << hold;
    EXPECT_NEAR(e.pose.yaw - start.yaw, 0.1, 0.01);
    for (int k = 0; k < 20; ++k) e = odometry.update(fleet_mapping::PointView::of(nan), t += 0.1, {0.1, 0.0, 0.01});
    EXPECT_NEAR(e.pose.yaw - start.yaw, hold ? 0.1 : 0.3, 0.01) << "blind beyond blind_turn_time: held (pinned), hold " << hold;
  }
  fmap::DepthOdometry odometry(fmap::DepthOdometrySettings{}, robotModel().base_T_camera);
  EXPECT_FALSE(odometry.update(fleet_mapping::PointView::of(std::vector<Eigen::Vector3f>{}), 1.0, {0.1, 0.0, 0.0}).blind);
}

TEST(DepthOdometryInSim, LostTooLongItStartsANewLocalMapWhereItIs) {
  const fs::World world = fs::loadWorldFile(fm_test::sourcePath("config/worlds/office.yaml"));
  StandingRobot robot(world, {2.0, 2.0, -2.356});
  fmap::DepthOdometrySettings s;
  s.recovery_frames = 2;
  fmap::DepthOdometry odometry(s, robotModel().base_T_camera);
  double t = 0.0;
  goBlank(odometry, robot, s.lost_after + s.recovery_frames + 1, t);
  EXPECT_EQ(odometry.localMapsStarted(), 2u);
  // Carried 0.4 m and turned 20 deg meanwhile: the new local map takes this view as its reference.
  StandingRobot carried(world, {2.3, 2.25, -2.0});
  const std::vector<Eigen::Vector3f> there = carried.frame();
  EXPECT_EQ(odometry.update(fleet_mapping::PointView::of(there), t += 0.1, {}).state, fmap::OdometryState::kTracking);
  const fmap::OdometryEstimate back = odometry.update(fleet_mapping::PointView::of(there), t += 0.1, {});
  EXPECT_TRUE(back.match.ok) << back.why;
  EXPECT_LT(std::hypot(back.pose.x, back.pose.y), 0.01) << "standing still again, the pose must stay put";
}

TEST(DepthOdometryInSim, CallsALongCorridorDegenerateAndGrowsItsCovarianceAlongIt) {
  // Driving down a bare 1.6 m corridor, 30 m long: the scan pins the position across it, not along it.
  const fs::World world = fm_test::worldFromYaml(
      "name: corridor\nwall_height: 2.5\nwall_thickness: 0.1\nwalls:\n  - {from: [-15, 0.8], to: [15, 0.8]}\n"
      "  - {from: [-15, -0.8], to: [15, -0.8]}\n");
  StandingRobot robot(world, {-5.0, 0.0, 0.0});
  fmap::DepthOdometrySettings s;
  s.motion.track_width = robotModel().track_width;
  fmap::DepthOdometry odometry(s, robotModel().base_T_camera);
  fmap::CommandedMotion commands(s.motion);
  fmap::OdometryEstimate e;
  std::map<fmap::OdometryState, int> states;
  for (int step = 1; step <= 200; ++step) {  // 2 s at 0.3 m/s
    robot.sim.commandTracks(robot.r, 0.3, 0.3);
    commands.command(robot.sim.time(), 0.3, 0.3);
    robot.sim.step();
    if (step % 7) continue;
    const std::vector<Eigen::Vector3f> seen = robot.frame();
    e = odometry.update(fleet_mapping::PointView::of(seen), robot.sim.time(), commands.takeUntil(robot.sim.time()));
    ++states[e.state];
  }
  EXPECT_EQ(e.state, fmap::OdometryState::kDegenerate);
  EXPECT_GE(states[fmap::OdometryState::kDegenerate], 25);
  EXPECT_GT(e.covariance(0, 0), 2.0 * e.covariance(1, 1)) << "along " << e.covariance(0, 0) << ", across " << e.covariance(1, 1);
  EXPECT_LT(std::abs(e.pose.y), 0.02);
}

TEST(DepthOdometry, RefusesBadStampsAndMotionAndKeepsItsPose) {
  fmap::DepthOdometry odometry(fmap::DepthOdometrySettings{}, Eigen::Isometry3d::Identity());
  const std::vector<Eigen::Vector3f> none;
  ASSERT_TRUE(odometry.update(fleet_mapping::PointView::of(none), 1.0, {0.1, 0.0, 0.0}).ok);
  const Pose2D before = odometry.pose();
  EXPECT_FALSE(odometry.update(fleet_mapping::PointView::of(none), 0.5, {}).ok);  // backwards
  EXPECT_FALSE(odometry.update(fleet_mapping::PointView::of(none), NAN, {}).ok);
  EXPECT_FALSE(odometry.update(fleet_mapping::PointView::of(none), 2.0, {NAN, 0.0, 0.0}).ok);
  EXPECT_EQ(odometry.pose().x, before.x);
  fmap::DepthOdometrySettings bad;
  bad.motion.turn_slip = 0.5;
  EXPECT_THROW(fmap::DepthOdometry(bad, Eigen::Isometry3d::Identity()), fleet_mapping::SettingsError);
}

TEST(DepthOdometryInSim, ATurnOnTheSpotLeavesTheWallsWithinHalfADegree) {
  // Robot2's demo drive (config/demo_route_robot2.yaml: a little more than one turn on the spot in room 2), odom
  // from the depth camera and the track commands alone: the map it draws is turned by at most 0.5 deg against the
  // world. Before the motion model slowed turns by the tracks' longitudinal slip as the base does, it was 1.0 deg.
  fe::MappingRunOptions o;
  o.robot = "robot2";
  o.urdf_xml = fm_test::readFile(fm_test::sourcePath("urdf/tracked_robot.urdf"));
  o.sim = fs::readSimSettings(fleet_mapping::YamlParamSource::fromFile(fm_test::sourcePath("config/sim.yaml")));
  o.route = fs::Route({{0.0, 0.0, 1.0}, {-0.15, 0.15, 12.0}});  // that file's route after its 1 s start_delay
  o.matcher.enabled = false;
  o.depth_odometry = true;
  const fs::World world = fs::loadWorldFile(fm_test::sourcePath("config/worlds/office.yaml"));
  for (uint64_t seed : {1u, 2u, 3u}) {
    o.sim.seed = seed;
    const fe::MappingRunResult r = fe::runMappingInSim(world, o);
    const double deg = fe::mapRotationAgainst(r.mapper.occupancy(), r.truth) * 180.0 / M_PI;
    std::printf("seed %d: map turned %.3f deg, IoU %.3f\n", static_cast<int>(seed), deg, r.accuracy.iou);
    EXPECT_LE(std::abs(deg), 0.5) << "seed " << seed;
  }
}
