// The recogniser's segmentation on simulated camera frames of config/worlds/objects_room.yaml: the crate
// comes out whole from robot1's (west) and robot2's (south-west) viewpoint, the bin as one cluster.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "fleet_mapping/common/pinhole.h"
#include "fleet_mapping/recognition/recogniser.h"
#include "fleet_mapping/recognition/segmentation.h"
#include "fleet_mapping/robot/robot_model.h"
#include "fleet_mapping/sim/simulation.h"
#include "fleet_mapping/sim/world_loader.h"
#include "helpers/sim_helpers.h"

namespace fr = fleet_mapping::recognition;
namespace fs = fleet_mapping::sim;

namespace {

// The largest cluster whose centroid lies within 0.3 m of `at` (world frame), in the world frame.
std::vector<Eigen::Vector3d> worldClusterNear(const fr::Segmentation& r, const Eigen::Isometry3d& world_T_optical,
                                              const Eigen::Vector3d& at) {
  std::vector<Eigen::Vector3d> best;
  for (const auto& c : r.clusters) {
    std::vector<Eigen::Vector3d> w;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : c) w.push_back(world_T_optical * p.cast<double>()), mean += w.back();
    if ((mean.head<2>() / static_cast<double>(c.size()) - at.head<2>()).norm() < 0.3 && w.size() > best.size()) best = w;
  }
  return best;
}

// Points of the cluster whose centroid lies within 0.3 m of `at` (world frame), or 0.
size_t clusterNear(const fr::Segmentation& r, const Eigen::Isometry3d& world_T_optical, const Eigen::Vector3d& at) {
  size_t best = 0;
  for (const auto& c : r.clusters) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : c) mean += p.cast<double>();
    mean = world_T_optical * (mean / static_cast<double>(c.size()));
    if ((mean.head<2>() - at.head<2>()).norm() < 0.3) best = std::max(best, c.size());
  }
  return best;
}

}  // namespace

TEST(RecognitionSim, TheCrateIsWholeFromBothSidesAndTheBinIsOneCluster) {
  const auto model = fleet_mapping::robot::parseRobotModel(fm_test::readFile(fm_test::sourcePath("urdf/tracked_robot.urdf")));
  fs::Simulation sim(fs::loadWorldFile(fm_test::sourcePath("config/worlds/objects_room.yaml")), fs::SimSettings{});
  const size_t r1 = sim.addRobot("robot1", model, {1.8, 3.0, 0.0}), r2 = sim.addRobot("robot2", model, {2.08, 2.23, 0.698});
  for (const size_t r : {r1, r2}) {
    const auto depth = sim.renderCamera(r);
    const fr::Cloud cloud{depth.width, depth.height, fleet_mapping::depthToPoints(depth, sim.camera().intrinsics())};
    const fr::Segmentation seg = fr::segment(cloud, fr::SegmentationSettings{});
    const size_t crate = clusterNear(seg, sim.cameraPose(r), Eigen::Vector3d(3.0, 3.0, 0.0));
    std::printf("robot %zu: %zu clusters, %zu planes, crate cluster %zu points\n", r, seg.clusters.size(), seg.planes.size(), crate);
    EXPECT_GT(crate, 1000u) << "robot " << r;
    if (r == r1) {
      EXPECT_GT(clusterNear(seg, sim.cameraPose(r), Eigen::Vector3d(3.6, 2.4, 0.0)), 300u);  // the bin
    }
  }
}

// A crate face found (and set aside) before the floor brings the strip of floor along its own plane's line;
// that strip must go with the floor, not stick to the crate (it did: 300-400 floor points per view).
TEST(RecognitionSim, NoFloorStripSticksToTheCrateFromAnySide) {
  const auto model = fleet_mapping::robot::parseRobotModel(fm_test::readFile(fm_test::sourcePath("urdf/tracked_robot.urdf")));
  fs::SimSettings settings;
  settings.robots_visible = false;
  fs::Simulation sim(fs::loadWorldFile(fm_test::sourcePath("config/worlds/objects_room.yaml")), settings);
  for (double deg = 180; deg <= 260; deg += 20) {
    const double a = deg * M_PI / 180.0;
    const size_t r = sim.addRobot("r" + std::to_string(static_cast<int>(deg)), model,
                                  {3.0 + 1.2 * std::cos(a), 3.0 + 1.2 * std::sin(a), a - M_PI});
    const auto depth = sim.renderCamera(r);
    const fr::Cloud cloud{depth.width, depth.height, fleet_mapping::depthToPoints(depth, sim.camera().intrinsics())};
    const auto crate = worldClusterNear(fr::segment(cloud, fr::SegmentationSettings{}), sim.cameraPose(r), {3.0, 3.0, 0.0});
    const auto on_floor = std::count_if(crate.begin(), crate.end(), [](const Eigen::Vector3d& p) { return p.z() < 0.01; });
    std::printf("from %.0f deg: crate cluster %zu points, %ld on the floor\n", deg, crate.size(), static_cast<long>(on_floor));
    EXPECT_GT(crate.size(), 1000u) << deg << " deg";
    EXPECT_EQ(on_floor, 0) << deg << " deg";
  }
}

// The bin recorded by robot3 (west-south-west) is recognised by robot4 from the other side (171 deg round) and
// placed within 5 cm of its true centre; the crate in robot4's view is not taken for the bin. One frame each,
// one recorded view (the library's default threshold).
TEST(RecognitionSim, TheBinRecordedFromOneSideIsFoundFromTheOtherWithin5cm) {
  const auto model = fleet_mapping::robot::parseRobotModel(fm_test::readFile(fm_test::sourcePath("urdf/tracked_robot.urdf")));
  const auto world = fs::loadWorldFile(fm_test::sourcePath("config/worlds/objects_room.yaml"));
  fs::Simulation sim(world, fs::SimSettings{});
  const size_t recorder = sim.addRobot("robot3", model, world.findRobot("robot3")->pose);
  const size_t finder = sim.addRobot("robot4", model, world.findRobot("robot4")->pose);
  const std::string dir = ::testing::TempDir() + "/bin_library";
  std::filesystem::remove_all(dir);
  fr::SignatureLibrary library(dir);
  auto frame = [&](size_t r) {
    const auto depth = sim.renderCamera(r);
    const fr::Cloud cloud{depth.width, depth.height, fleet_mapping::depthToPoints(depth, sim.camera().intrinsics())};
    return fr::recogniseFrame(cloud, fr::SegmentationSettings{}, fr::DescriptorSettings{}, library);
  };
  const fr::FrameResult seen = frame(recorder);
  ASSERT_FALSE(seen.detections.empty()) << seen.status;
  const Eigen::Vector3d bin(3.6, 2.4, 0.0), crate(3.0, 3.0, 0.0);
  const Eigen::Vector3d recorded = sim.cameraPose(recorder) * fr::objectCentre(seen.detections[0]);  // largest first
  ASSERT_LT((recorded - bin).head<2>().norm(), 0.1) << "robot3's largest cluster is not the bin";
  std::string why;
  ASSERT_TRUE(library.add("bin", seen.detections[0].vfh, seen.detections[0].extent.norm(), why)) << why;

  bool found = false;
  for (const auto& d : frame(finder).detections) {
    const Eigen::Vector3d at = sim.cameraPose(finder) * fr::objectCentre(d);
    std::printf("robot4: cluster of %zu points at (%.3f, %.3f): %s, chi2 %.3f (threshold %.3f)\n", d.points.size(), at.x(),
                at.y(), d.match.known ? d.match.object.c_str() : "unknown", d.match.distance, d.match.threshold);
    if ((at - crate).head<2>().norm() < 0.3) {
      EXPECT_FALSE(d.match.known) << "the crate was taken for the bin";
    }
    if ((at - bin).head<2>().norm() < 0.3) {
      found = d.match.known;
      EXPECT_TRUE(d.match.known);
      EXPECT_LT((at - bin).head<2>().norm(), 0.05);
    }
  }
  EXPECT_TRUE(found);
  std::filesystem::remove_all(dir);
}

// The office's bin 2.4-2.6 m away from two stops of the demo drive: consecutive frames from one pose must
// give nearly the same signature. (Points whose normal was undefined once made VFH's mean normal NaN and
// threw every angle into one bin: chi-square 1.5 between two frames.)
TEST(RecognitionSim, TheBinsSignatureIsSteadyFromFrameToFrame) {
  const auto model = fleet_mapping::robot::parseRobotModel(fm_test::readFile(fm_test::sourcePath("urdf/tracked_robot.urdf")));
  const auto world = fs::loadWorldFile(fm_test::sourcePath("config/worlds/office.yaml"));
  const fleet_mapping::Pose2D poses[] = {{7.37, 3.69, 128 * M_PI / 180}, {4.66, 3.76, 84 * M_PI / 180}};
  double worst = 0.0;
  for (const int stride : {3, 4, 5}) {
    fs::SimSettings settings;
    settings.robots_visible = false;
    fs::Simulation sim(world, settings);
    fr::SegmentationSettings seg;
    seg.pixel_stride = stride;
    for (const auto& pose : poses) {
      const size_t r = sim.addRobot("r" + std::to_string(sim.robotCount()), model, pose);
      fr::Signature previous{};
      for (int frame = 0; frame < 4; ++frame) {
        const auto depth = sim.renderCamera(r);
        const fr::Cloud cloud{depth.width, depth.height, fleet_mapping::depthToPoints(depth, sim.camera().intrinsics())};
        const auto bin = worldClusterNear(fr::segment(cloud, seg), sim.cameraPose(r), {5.5, 6.0, 0.0});
        ASSERT_GT(bin.size(), 200u) << "stride " << stride;
        std::vector<Eigen::Vector3f> in_camera;
        for (const auto& p : bin) in_camera.push_back((sim.cameraPose(r).inverse() * p).cast<float>());
        const fr::Description d = fr::describe(in_camera, fr::DescriptorSettings{});
        ASSERT_TRUE(d.ok) << d.why;
        if (frame > 0) worst = std::max(worst, fr::signatureDistance(previous, d.vfh));
        previous = d.vfh;
      }
    }
  }
  std::printf("worst frame-to-frame chi-square of the bin: %.3f\n", worst);
  EXPECT_LT(worst, 0.15);
}
