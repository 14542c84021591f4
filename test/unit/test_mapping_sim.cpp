// The mapper against the simulator: matching recovers a known pose error, drift correction beats raw odometry
// on a short drive, and the map-rotation measure of eval_mapping reads a turned map's angle.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/eval/map_rotation.h"
#include "fleet_mapping/eval/mapping_run.h"
#include "fleet_mapping/merging/grid_image.h"
#include "fleet_mapping/robot/robot_model.h"
#include "fleet_mapping/sim/sim_params.h"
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

TEST(MapperInSim, DriftCorrectionBeatsRawOdometryOnAShortDrive) {
  // Down room 1 past the pillar and a left turn (the demo route's first 12 s), the drift of the sim's defaults:
  // corrected, the final pose is within a quarter of raw odometry's error and the map scores a better IoU.
  fe::MappingRunOptions o;
  o.urdf_xml = fm_test::readFile(fm_test::sourcePath("urdf/tracked_robot.urdf"));
  o.sim = fs::readSimSettings(fleet_mapping::YamlParamSource::fromFile(fm_test::sourcePath("config/sim.yaml")));
  o.route = fs::Route({{0.4, 0.4, 9.0}, {-0.2, 0.2, 2.0}, {0.3, 0.3, 1.0}});
  o.frame_stride = 2;
  const fs::World world = fs::loadWorldFile(fm_test::sourcePath("config/worlds/office.yaml"));
  fe::MappingRunOptions raw = o;
  raw.matcher.enabled = false;
  const fe::MappingRunResult uncorrected = fe::runMappingInSim(world, raw);
  const fe::MappingRunResult corrected = fe::runMappingInSim(world, o);
  std::printf("raw: %.3f m, IoU %.3f; corrected: %.3f m, IoU %.3f\n", uncorrected.final_position_error,
              uncorrected.accuracy.iou, corrected.final_position_error, corrected.accuracy.iou);
  ASSERT_GT(uncorrected.final_position_error, 0.05) << "the drive must drift for the comparison to mean anything";
  EXPECT_LE(corrected.final_position_error, 0.25 * uncorrected.final_position_error);
  EXPECT_GT(corrected.accuracy.iou, uncorrected.accuracy.iou + 0.1);
}

TEST(MapRotation, ReadsTheAngleOfATurnedMap) {
  // The office's ground truth at 1 cm, turned by 1 deg about a point in room 1, against itself unturned.
  const fs::World world = fs::loadWorldFile(fm_test::sourcePath("config/worlds/office.yaml"));
  const fleet_mapping::OccupancyGridData truth = fe::groundTruthGrid(world, 0.01, 0.05, 0.34, {1.5, 3.0, 0.0});
  for (double deg : {1.0, -0.5, 0.0}) {
    const cv::Mat cells = fleet_mapping::merging::cellImage(truth);
    cv::Mat turned;
    const cv::Point2f pivot(static_cast<float>((1.5 - truth.origin.x()) / 0.01), static_cast<float>((3.0 - truth.origin.y()) / 0.01));
    // Rows run along +y, so OpenCV's angle (clockwise on screen) turns the map counter-clockwise here.
    cv::warpAffine(cells, turned, cv::getRotationMatrix2D(pivot, -deg, 1.0), cells.size(), cv::INTER_NEAREST,
                   cv::BORDER_CONSTANT, cv::Scalar(fleet_mapping::merging::kUnknownCell));
    const auto map = fleet_mapping::merging::gridFromCellImage(turned, truth.resolution, truth.origin);
    EXPECT_NEAR(fe::mapRotationAgainst(map, truth) * 180.0 / M_PI, deg, 0.15) << deg << " deg";
  }
}
