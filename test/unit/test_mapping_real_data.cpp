// The mapper's inputs and outputs on real recorded data from ../shared/data (skipped when absent).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <sstream>

#include "fleet_mapping/common/pinhole.h"
#include "fleet_mapping/common/text_file.h"
#include "fleet_mapping/io/pcd_file.h"
#include "fleet_mapping/mapping/mapper.h"

namespace fm = fleet_mapping;

namespace {

std::string data(const std::string& rel) { return std::string(FM_SOURCE_DIR) + "/../shared/data/" + rel; }

#define REQUIRE_DATA(path)                                                                   \
  if (!std::ifstream(path)) GTEST_SKIP() << "../shared/data not present (" << path << ")"

// <tag>number</tag> inside the <depth> block of the grabber's intrinsics file.
double depthIntrinsic(const std::string& xml, const std::string& tag) {
  const std::string depth = xml.substr(xml.find("<depth>"));
  std::smatch m;
  EXPECT_TRUE(std::regex_search(depth, m, std::regex("<" + tag + ">([^<]+)</" + tag + ">"))) << tag;
  return std::stod(m[1]);
}

}  // namespace

TEST(RealData, GrabberDepthImageBackProjectsToTheRecordedCloud) {
  const std::string base = data("pcd/pcl_test/grabber_sequences/frame_20121214T142255.814212");
  REQUIRE_DATA(base + "_depth.tiff");
  const cv::Mat raw = cv::imread(base + "_depth.tiff", cv::IMREAD_ANYDEPTH);
  ASSERT_EQ(raw.type(), CV_16U);
  const std::string xml = fm::readTextFile(base + "_intrinsics.xml");
  fm::PinholeIntrinsics k;
  k.width = raw.cols, k.height = raw.rows;
  k.fx = depthIntrinsic(xml, "focal_length_x"), k.fy = depthIntrinsic(xml, "focal_length_y");
  k.cx = depthIntrinsic(xml, "principal_point_x"), k.cy = depthIntrinsic(xml, "principal_point_y");
  const double factor = depthIntrinsic(xml, "z_multiplication_factor");
  fm::DepthImage depth(raw.cols, raw.rows);
  for (int v = 0; v < raw.rows; ++v)
    for (int u = 0; u < raw.cols; ++u) {
      const uint16_t mm = raw.at<uint16_t>(v, u);
      if (mm > 0) depth.at(u, v) = static_cast<float>(mm * factor);
    }
  const std::vector<Eigen::Vector3f> mine = fm::depthToPoints(depth, k);
  fm::io::XyzCloud recorded;
  std::string why;
  ASSERT_TRUE(fm::io::loadPcdXyz(base + ".pcd", recorded, why)) << why;
  ASSERT_EQ(recorded.points.size(), mine.size());
  size_t finite = 0, mismatched = 0;
  double worst = 0.0;
  for (size_t i = 0; i < mine.size(); ++i) {
    const bool a = mine[i].allFinite(), b = recorded.points[i].allFinite();
    if (a != b) ++mismatched;
    if (!a || !b) continue;
    ++finite;
    worst = std::max(worst, static_cast<double>((mine[i] - recorded.points[i]).norm()));
  }
  EXPECT_EQ(finite, 271575u);  // as SOURCES.md counts
  EXPECT_EQ(mismatched, 0u);
  EXPECT_LT(worst, 1e-4) << "metres";
}

namespace {
// 4x4 row-major pose text (the MRPT keyframes' .txt): the camera in the dataset frame (z up, floor ~0).
Eigen::Isometry3d readPose(const std::string& path) {
  std::istringstream in(fm::readTextFile(path));
  std::string line;
  Eigen::Matrix4d m;
  int row = 0;
  while (row < 4 && std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    for (int c = 0; c < 4; ++c) ls >> m(row, c);
    ++row;
  }
  return Eigen::Isometry3d(m);
}
}  // namespace

TEST(RealData, MrptKeyframesWithKnownPosesFuseIntoOneGrid) {
  REQUIRE_DATA(data("pcd/mrpt_pbmap/pbmap_pose0.txt"));
  std::vector<fm::io::XyzCloud> clouds(4);
  std::vector<Eigen::Isometry3d> poses(4);
  for (int i = 0; i < 4; ++i) {
    std::string why;
    ASSERT_TRUE(fm::io::loadPcdXyz(data("pcd/mrpt_pbmap/pbmap_pointcloud" + std::to_string(i) + ".pcd"), clouds[i], why)) << why;
    poses[i] = readPose(data("pcd/mrpt_pbmap/pbmap_pose" + std::to_string(i) + ".txt"));
  }
  fm::mapping::MapperSettings ms;
  ms.resolution = 0.02;
  ms.robot_height = 1.0;
  ms.bearing_step = 0.005;  // 160x120 keyframes
  fm::mapping::MatcherSettings off;
  off.enabled = false;
  // Fuses all four keyframes (each turned +-perturb about its camera) and returns, for frame k, the share of
  // its band points on (within 2 cells of) an occupied cell, and of its floor points on a known cell.
  struct Share {
    double obstacles = 0.0, floor = 0.0;
    size_t band = 0;
  };
  auto kept = [&](double perturb, int k) {
    fm::mapping::Mapper m(ms, off);
    std::vector<Eigen::Isometry3d> used(4);
    for (int i = 0; i < 4; ++i) {
      used[i] = poses[i];
      const Eigen::Vector3d at = used[i].translation();
      used[i].pretranslate(-at).prerotate(Eigen::AngleAxisd(i % 2 ? perturb : -perturb, Eigen::Vector3d::UnitZ())).pretranslate(at);
      m.insert(fm::PointView::of(clouds[i].points), used[i]);
    }
    size_t on = 0, band = 0, floor = 0, floor_known = 0;
    for (const auto& p : clouds[k].points) {
      if (!p.allFinite()) continue;
      const Eigen::Vector3d w = used[k] * p.cast<double>();
      if (w.z() < ms.floor_clearance) {
        const int8_t v = m.grid().value(m.grid().cellOf(w.x()), m.grid().cellOf(w.y()));
        ++floor, floor_known += v != fm::mapping::TiledGrid::kUnknown;
        continue;
      }
      if (w.z() > ms.robot_height) continue;
      ++band;
      bool occ = false;
      for (int dy = -2; dy <= 2 && !occ; ++dy)
        for (int dx = -2; dx <= 2 && !occ; ++dx) {
          const int8_t v = m.grid().value(m.grid().cellOf(w.x()) + dx, m.grid().cellOf(w.y()) + dy);
          occ = v != fm::mapping::TiledGrid::kUnknown && v > 0;
        }
      on += occ;
    }
    Share s;
    s.band = band;
    s.obstacles = band ? static_cast<double>(on) / band : 0.0;
    s.floor = floor ? static_cast<double>(floor_known) / floor : 0.0;
    return s;
  };
  double known_sum = 0.0, wrong_sum = 0.0;
  int frames_with_obstacles = 0;
  for (int k = 0; k < 4; ++k) {
    const Share right = kept(0.0, k), wrong = kept(0.2, k);
    std::printf("frame %d: %zu band points, %.3f on obstacles (%.3f with 11 deg errors), floor %.3f known\n", k,
                right.band, right.obstacles, wrong.obstacles, right.floor);
    // A band scan stops clearing at the nearest obstacle of a bearing, so floor a camera sees over a low
    // object from above stays unknown (frame 3 looks down on the most objects: 0.42 of its floor known).
    EXPECT_GT(right.floor, 0.4) << "frame " << k << ": its floor should be in the fused grid";
    if (right.band < 100) continue;  // frame 0 sees only floor
    ++frames_with_obstacles;
    EXPECT_GT(right.obstacles, 0.5) << "frame " << k << ": the others' rays should not erase its obstacles";
    known_sum += right.obstacles, wrong_sum += wrong.obstacles;
  }
  EXPECT_GE(frames_with_obstacles, 2);
  // Measured on this data: 0.805 against 0.772 (frames 1-3). The poses matter, if modestly: the scene is
  // mostly floor seen from above.
  EXPECT_GT(known_sum, wrong_sum);
}
