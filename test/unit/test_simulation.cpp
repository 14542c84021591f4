#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "fleet_mapping/robot/robot_model.h"
#include "fleet_mapping/sim/collision.h"
#include "fleet_mapping/sim/simulation.h"
#include "fleet_mapping/sim/trajectory_log.h"
#include "fleet_mapping/sim/world_raster.h"
#include "helpers/sim_helpers.h"

namespace fs = fleet_mapping::sim;

namespace {

fleet_mapping::robot::RobotModel shippedRobot() {
  return fleet_mapping::robot::parseRobotModel(fm_test::readFile(fm_test::sourcePath("urdf/tracked_robot.urdf")));
}

void run(fs::Simulation& sim, size_t robot, double left, double right, double seconds) {
  for (int i = 0; i < static_cast<int>(std::lround(seconds / sim.dt())); ++i) {
    sim.commandTracks(robot, left, right);
    sim.step();
  }
}

}  // namespace

TEST(Simulation, CommandedRobotMovesAndStopsWhenCommandsStop) {
  fs::Simulation sim(fm_test::worldFromYaml("name: open\n"), fs::SimSettings{});
  const size_t r = sim.addRobot("robot1", shippedRobot(), {0, 0, 0});
  run(sim, r, 0.5, 0.5, 2.0);
  const double x = sim.robot(r).base.pose().x;
  EXPECT_GT(x, 0.8);
  for (int i = 0; i < 200; ++i) sim.step();  // no command for 2 s: stops after command_timeout
  EXPECT_NEAR(sim.robot(r).base.leftSpeed(), 0.0, 1e-12);
  EXPECT_LT(sim.robot(r).base.pose().x - x, 0.5 * 0.5 + 0.1);
}

TEST(Simulation, WallStopsTheRobotAtItsFootprint) {
  fs::Simulation sim(fm_test::worldFromYaml("walls: [{from: [2, -3], to: [2, 3]}]\n"), fs::SimSettings{});
  const size_t r = sim.addRobot("robot1", shippedRobot(), {0, 0, 0});
  run(sim, r, 0.5, 0.5, 8.0);
  const double front = sim.robot(r).base.pose().x + sim.robot(r).model.footprint[1].x();
  EXPECT_LE(front, 1.95 + 1e-9);  // never inside the wall face at x = 1.95
  EXPECT_GT(front, 1.90);         // but got right up to it
  EXPECT_GT(sim.robot(r).collisions, 0u);
}

TEST(Simulation, RobotPassesUnderAHighTableButNotALowOne) {
  const auto model = shippedRobot();
  const fs::World w = fm_test::worldFromYaml(
      "tables:\n  - {center: [2, 0], size: [1.6, 1.2], height: 0.75}\n"
      "  - {center: [2, 5], size: [1.6, 1.2], height: 0.30}\n");
  EXPECT_FALSE(fs::footprintCollides(w, {}, model.footprint, {2.0, 0.0, 0.0}, model.height));
  EXPECT_TRUE(fs::footprintCollides(w, {}, model.footprint, {2.0, 5.0, 0.0}, model.height));
}

TEST(Collision, ClearanceIsTheGapBetweenFootprintAndObstacle) {
  const auto model = shippedRobot();
  // A wall face at x = 1.95; the footprint's front edge is footprint[1].x() ahead of the base.
  const fs::World w = fm_test::worldFromYaml("walls: [{from: [2, -3], to: [2, 3]}]\n");
  const double front = model.footprint[1].x();
  EXPECT_NEAR(fs::footprintClearance(w, model.footprint, {1.95 - front - 0.2, 0.0, 0.0}, model.height), 0.2, 0.01);
  EXPECT_NEAR(fs::footprintClearance(w, model.footprint, {0.0, 0.0, 0.0}, model.height, 0.5), 0.5, 1e-9);  // capped
  EXPECT_DOUBLE_EQ(fs::footprintClearance(w, model.footprint, {1.95 - front + 0.05, 0.0, 0.0}, model.height), 0.0);
  const auto grown = fs::grownFootprint(model.footprint, 0.1);
  EXPECT_NEAR(grown[1].x(), front + 0.1, 1e-9);  // a rectangle grows by d on every side, either winding
  std::vector<Eigen::Vector2d> reversed(model.footprint.rbegin(), model.footprint.rend());
  EXPECT_NEAR(fs::grownFootprint(reversed, 0.1)[2].x(), front + 0.1, 1e-9);
}

TEST(Simulation, SameSeedGivesTheSameRun) {
  auto frame = [](uint64_t seed) {
    fs::SimSettings s;
    s.seed = seed;
    s.drift.noise_per_sqrt_metre = 0.01;
    fs::Simulation sim(fs::loadWorldFile(fm_test::sourcePath("config/worlds/office.yaml")), s);
    const size_t r = sim.addRobot("robot1", shippedRobot(), {1.5, 3.0, 0.0});
    run(sim, r, 0.3, 0.4, 1.0);
    return std::make_pair(sim.renderCamera(r), sim.robot(r).odometry.pose());
  };
  const auto a = frame(3), b = frame(3), c = frame(4);
  EXPECT_EQ(0, std::memcmp(a.first.depth.data(), b.first.depth.data(), a.first.depth.size() * 4));
  EXPECT_DOUBLE_EQ(a.second.x, b.second.x);
  EXPECT_NE(0, std::memcmp(a.first.depth.data(), c.first.depth.data(), a.first.depth.size() * 4));
}

TEST(Simulation, RobotsSeeEachOther) {
  fs::SimSettings s;
  s.camera.noise = false;
  fs::Simulation sim(fm_test::worldFromYaml("name: open\n"), s);
  const size_t a = sim.addRobot("robot1", shippedRobot(), {0, 0, 0});
  sim.addRobot("robot2", shippedRobot(), {2.5, 0, M_PI});
  const fleet_mapping::DepthImage img = sim.renderCamera(a);
  // robot2's body front is at x = 2.5 - 0.425; robot1's camera at x = 0.4
  EXPECT_NEAR(img.at(320, 250), 2.5 - 0.425 - 0.4, 0.02);
}

TEST(Simulation, CameraPoseComesFromTheUrdf) {
  fs::Simulation sim(fm_test::worldFromYaml("name: open\n"), fs::SimSettings{});
  const size_t r = sim.addRobot("robot1", shippedRobot(), {1.0, 2.0, M_PI / 2});
  const Eigen::Isometry3d T = sim.cameraPose(r);
  EXPECT_NEAR((T.translation() - Eigen::Vector3d(1.0, 2.4, 0.2)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((T.linear().col(2) - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-9);  // looks along +y
}

TEST(TrajectoryLog, OdometryIsComparedInTheWorldFrame) {
  fs::TrajectoryLog log;
  log.add({0.0, {5, 5, M_PI / 2}, {0, 0, 0}});
  log.add({1.0, {5, 6, M_PI / 2}, {1.1, 0, 0}});  // odom says 1.1 m forward, truth 1.0 m
  EXPECT_NEAR(log.odomInWorld().back().y, 6.1, 1e-9);
  EXPECT_NEAR(log.finalPositionError(), 0.1, 1e-9);
  EXPECT_NEAR(log.distanceTravelled(), 1.0, 1e-9);
}

TEST(WorldRaster, TableIsABlockForTheBandItReaches) {
  const fs::World w = fm_test::worldFromYaml("tables: [{center: [2, 2], size: [1.0, 1.0], height: 0.75}]\n");
  const auto low = fs::rasterizeWorld(w, 0.05, 0.02, 0.34), tall = fs::rasterizeWorld(w, 0.05, 0.02, 1.0);
  auto count = [](const fs::OccupancyRaster& r) {
    size_t n = 0;
    for (auto c : r.occupied) n += c;
    return n;
  };
  EXPECT_GE(count(low), 4u);            // four 5 cm legs, one to four cells each
  EXPECT_LE(count(low), 16u);
  EXPECT_GT(count(tall), 18u * 18u);    // the whole top
}

TEST(Simulation, DriftFreeOdometryFollowsTheTruthThroughSlip) {
  fs::Simulation sim(fm_test::worldFromYaml("name: open\n"), fs::SimSettings{});  // slip on, drift 0
  const size_t r = sim.addRobot("robot1", shippedRobot(), {0, 0, 0});
  run(sim, r, 0.4, 0.4, 2.0);
  run(sim, r, -0.2, 0.2, 2.0);
  run(sim, r, 0.3, 0.5, 2.0);
  const auto& odom = sim.robot(r).odometry.pose();
  const auto& truth = sim.robot(r).base.pose();
  EXPECT_NEAR(odom.x, truth.x, 1e-6);
  EXPECT_NEAR(odom.y, truth.y, 1e-6);
  EXPECT_NEAR(odom.yaw, truth.yaw, 1e-6);
}

TEST(Simulation, ConfiguredDriftMakesOdometryWander) {
  fs::SimSettings s;
  s.drift.turn_calibration_error = 0.03;
  fs::Simulation sim(fm_test::worldFromYaml("name: open\n"), s);
  const size_t r = sim.addRobot("robot1", shippedRobot(), {0, 0, 0});
  run(sim, r, -0.2, 0.2, 4.0);
  EXPECT_NEAR(sim.robot(r).odometry.pose().yaw, sim.robot(r).base.pose().yaw / 1.03, 1e-3);
}
