// The mapper's inputs and outputs on real recorded data from ../shared/data (skipped when absent).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <sstream>

#include "fleet_mapping/common/pinhole.h"
#include "fleet_mapping/io/pcd_file.h"
#include "fleet_mapping/mapping/mapper.h"

namespace fm = fleet_mapping;

namespace {

std::string data(const std::string& rel) { return std::string(FM_SOURCE_DIR) + "/../shared/data/" + rel; }

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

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
  const std::string xml = slurp(base + "_intrinsics.xml");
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
