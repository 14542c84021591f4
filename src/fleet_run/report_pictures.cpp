// The report's pictures: maps drawn small enough for a page with their thin walls kept, the robots' paths on the
// merged map, coverage over time.
#include "report_pictures.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <stdexcept>

#include "fleet_mapping/common/pose_lift.h"
#include "fleet_mapping/eval/coverage_plot.h"

namespace fleet_mapping {
namespace fleet_run {

cv::Scalar robotColour(size_t index) {
  static const cv::Scalar colours[] = {{40, 40, 220}, {40, 160, 40}, {220, 90, 20}, {20, 160, 220}, {160, 40, 160}};
  return colours[index % 5];
}

int shrinkFactor(const GridGeometry& g, int max_side) {
  const int side = std::max(1, std::max(g.width, g.height));
  if (2 * side <= max_side) return -(max_side / side);  // a coarse map: cells drawn several pixels wide
  return std::max(1, (side + max_side - 1) / max_side);
}

// Grey map image (walls black, free white, unknown grey), top row = highest y; k > 1: shrunk by k keeping the
// darkest, k < -1: each cell -k pixels wide.
cv::Mat mapImage(const OccupancyGridData& g, int k) {
  cv::Mat img(g.height, g.width, CV_8U);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const int8_t v = g.at(x, y);
      img.at<uint8_t>(g.height - 1 - y, x) = v < 0 ? 205 : (v >= 65 ? 0 : (v <= 19 ? 254 : 160));
    }
  if (k > 1) {
    cv::erode(img, img, cv::Mat::ones(k, k, CV_8U));
    cv::resize(img, img, cv::Size(std::max(1, g.width / k), std::max(1, g.height / k)), 0, 0, cv::INTER_NEAREST);
  } else if (k < -1) {
    cv::resize(img, img, cv::Size(), -k, -k, cv::INTER_NEAREST);
  }
  cv::Mat colour;
  cv::cvtColor(img, colour, cv::COLOR_GRAY2BGR);
  return colour;
}

// Each robot's true path (world frame) drawn on the merged map, in the robot's colour, a dot where it started.
cv::Mat mergedWithPaths(const OccupancyGridData& merged, const Pose2D& world_T_merged, const RunLog& log, int k) {
  cv::Mat img = mapImage(merged, k);
  const Pose2D merged_T_world = inverse(world_T_merged);
  auto px = [&](double x, double y) {
    const double cells_per_px = k < -1 ? -1.0 / k : k;
    const Eigen::Vector2d q = merged.toGrid(transformPoint(merged_T_world, {x, y})) / (merged.resolution * cells_per_px);
    return cv::Point(static_cast<int>(q.x()), img.rows - 1 - static_cast<int>(q.y()));
  };
  size_t index = 0;
  for (const auto& [name, r] : log.robots) {
    std::vector<cv::Point> path;
    for (const PoseSample& s : log.poses)
      if (s.robot == name) path.push_back(px(s.x, s.y));
    if (!path.empty()) {
      cv::polylines(img, path, false, robotColour(index), 2, cv::LINE_AA);
      cv::circle(img, path.front(), 6, robotColour(index), cv::FILLED, cv::LINE_AA);
    }
    ++index;
  }
  return img;
}

void writePicture(const std::string& path, const cv::Mat& img) {
  if (!cv::imwrite(path, img)) throw std::runtime_error(path + ": cannot write it");
}

void writeCoverage(const RunLog& log, const std::string& path) {
  eval::CoverageCurve c;
  c.robots = static_cast<int>(log.robots.size());
  for (const CoverageSample& s : log.coverage) c.points.push_back({s.t, s.coverage});
  if (!eval::writeCoveragePlot({c}, "coverage of the reachable free area", path, "(dashed 95 %; sim time s)"))
    throw std::runtime_error(path + ": cannot write it");
}

}  // namespace fleet_run
}  // namespace fleet_mapping
