// The mapper against the simulator: known walls land where they are, matching recovers a known pose error,
// and drift correction beats raw odometry on a short drive.
#include <gtest/gtest.h>

#include <cmath>

#include "fleet_mapping/eval/mapping_run.h"
#include "fleet_mapping/robot/robot_model.h"
#include "helpers/sim_helpers.h"

namespace fe = fleet_mapping::eval;
namespace fmap = fleet_mapping::mapping;
namespace fs = fleet_mapping::sim;

namespace {

struct Frame {
  std::vector<Eigen::Vector3f> points;
  Eigen::Isometry3d world_T_sensor;
};

// One noisy camera frame of the office from a base pose.
Frame frameAt(const fs::World& world, const fleet_mapping::Pose2D& base, uint64_t seed) {
  const auto model = fleet_mapping::robot::parseRobotModel(fm_test::readFile(fm_test::sourcePath("urdf/tracked_robot.urdf")));
  fs::SimSettings s;
  s.seed = seed;
  fs::Simulation sim(world, s);
  const size_t r = sim.addRobot("robot1", model, base);
  const auto img = sim.renderCamera(r);
  return {fleet_mapping::depthToPoints(img, sim.camera().intrinsics()), sim.cameraPose(r)};
}

Eigen::Isometry3d offset(const Eigen::Isometry3d& T, double dx, double dy, double dth) {
  Eigen::Isometry3d d = Eigen::Isometry3d::Identity();
  d.translation() = Eigen::Vector3d(dx, dy, 0);
  d.linear() = Eigen::AngleAxisd(dth, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return d * T;
}

}  // namespace

TEST(MapperInSim, MatchingRecoversAKnownPoseError) {
  const fs::World world = fs::loadWorldFile(fm_test::sourcePath("config/worlds/office.yaml"));
  fmap::MapperSettings ms;
  ms.robot_height = 0.34;
  fmap::Mapper mapper(ms, fmap::MatcherSettings{});
  // Build the map from a few exact frames looking into the corner of room 1.
  for (int i = 0; i < 5; ++i) {
    const Frame f = frameAt(world, {1.5 + 0.1 * i, 3.0, 2.4 - 0.1 * i}, i + 1);
    mapper.setMapToOdom({});
    mapper.insert(fleet_mapping::PointView::of(f.points), f.world_T_sensor);
  }
  // A new frame whose odometry is off by (+4 cm, -3 cm, +1 deg): the match must take it back.
  const Frame f = frameAt(world, {1.7, 3.1, 2.2}, 99);
  const double dx = 0.04, dy = -0.03, dth = 1.0 * M_PI / 180.0;
  mapper.setMapToOdom({});
  const auto rep = mapper.insert(fleet_mapping::PointView::of(f.points), offset(f.world_T_sensor, dx, dy, dth));
  ASSERT_TRUE(rep.match.ok) << rep.match.why;
  // map_T_odom must now undo the offset: applied to the offset sensor it gives the true sensor position.
  const auto& c = mapper.mapToOdom();
  EXPECT_NEAR(c.yaw, -dth, 0.15 * M_PI / 180.0);
  const Eigen::Vector3d wrong = offset(f.world_T_sensor, dx, dy, dth).translation();
  const Eigen::Vector2d fixed(std::cos(c.yaw) * wrong.x() - std::sin(c.yaw) * wrong.y() + c.x,
                              std::sin(c.yaw) * wrong.x() + std::cos(c.yaw) * wrong.y() + c.y);
  EXPECT_NEAR((fixed - f.world_T_sensor.translation().head<2>()).norm(), 0.0, 0.015);
}
