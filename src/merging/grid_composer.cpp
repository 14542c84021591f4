#include "fleet_mapping/merging/grid_composer.h"

#include <algorithm>
#include <cmath>

#include "fleet_mapping/common/pose_lift.h"
#include <limits>
#include <opencv2/imgproc.hpp>

#include "fleet_mapping/merging/grid_image.h"

namespace fleet_mapping {
namespace merging {
namespace {

// Global-frame bounds of a placed grid's corners.
void extend(const PlacedGrid& pg, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
  const OccupancyGridData& g = *pg.grid;
  const Eigen::Vector2d size(g.width * g.resolution, g.height * g.resolution);
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d c = transformPoint(pg.global_T_grid, g.origin + Eigen::Vector2d(k & 1 ? size.x() : 0, k & 2 ? size.y() : 0));
    lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
  }
}

// Pixels of the output -> pixels of the grid (warpAffine's inverse map); pixel centres at integers.
cv::Matx23d outputToGrid(const PlacedGrid& pg, const Eigen::Vector2d& origin, double r) {
  const OccupancyGridData& g = *pg.grid;
  const Pose2D inv = inverse(pg.global_T_grid);
  const double c = std::cos(inv.yaw), s = std::sin(inv.yaw), k = r / g.resolution;
  // grid pixel = (inv(origin + r (u + 0.5)) - g.origin) / g.res - 0.5
  const Eigen::Vector2d base = (transformPoint(inv, origin + Eigen::Vector2d(0.5 * r, 0.5 * r)) - g.origin) / g.resolution -
                               Eigen::Vector2d(0.5, 0.5);
  return {c * k, -s * k, base.x(), s * k, c * k, base.y()};
}

uint8_t combine(std::vector<uint8_t>& known, const std::string& mode) {
  if (known.empty()) return kUnknownCell;
  if (mode == "max") return *std::max_element(known.begin(), known.end());
  if (mode == "median") {
    std::nth_element(known.begin(), known.begin() + known.size() / 2, known.end());
    return known[known.size() / 2];
  }
  int sum = 0;
  for (uint8_t v : known) sum += v;
  return static_cast<uint8_t>((sum + static_cast<int>(known.size()) / 2) / static_cast<int>(known.size()));
}

}  // namespace

OccupancyGridData composeGrids(const std::vector<PlacedGrid>& grids, double r, const std::string& mode) {
  if (grids.empty() || !(r > 0.0)) return {};
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& pg : grids) extend(pg, lo, hi);
  const double wd = std::ceil((hi.x() - lo.x()) / r - 1e-9), hd = std::ceil((hi.y() - lo.y()) / r - 1e-9);
  // grids placed absurdly far apart (or a grid absurdly long): nothing rather than all memory
  if (!(wd >= 1.0 && hd >= 1.0 && wd <= kMaxComposedCells && hd <= kMaxComposedCells && wd * hd <= kMaxComposedCells)) return {};
  const int w = static_cast<int>(wd), h = static_cast<int>(hd);
  OccupancyGridData frame;
  frame.width = w, frame.height = h, frame.resolution = r, frame.origin = lo;
  std::vector<cv::Mat> warped;
  for (const auto& pg : grids) warped.push_back(warpInto(pg, frame));
  cv::Mat merged(h, w, CV_8U);
  std::vector<uint8_t> known;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      known.clear();
      for (const cv::Mat& m : warped)
        if (m.at<uint8_t>(y, x) != kUnknownCell) known.push_back(m.at<uint8_t>(y, x));
      merged.at<uint8_t>(y, x) = combine(known, mode);
    }
  return gridFromCellImage(merged, r, lo);
}

cv::Mat warpInto(const PlacedGrid& pg, const OccupancyGridData& frame) {
  cv::Mat out;
  cv::warpAffine(cellImage(*pg.grid), out, cv::Mat(outputToGrid(pg, frame.origin, frame.resolution)),
                 cv::Size(frame.width, frame.height), cv::INTER_NEAREST | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT,
                 cv::Scalar(kUnknownCell));
  return out;
}

cv::Mat drawOverlay(const std::vector<PlacedGrid>& grids, const OccupancyGridData& merged, int occupied_threshold) {
  static const cv::Vec3b colours[] = {{200, 60, 0}, {0, 0, 220}, {0, 160, 0}, {0, 140, 230}, {180, 0, 180}, {160, 160, 0}};
  const cv::Mat cells = cellImage(merged);
  cv::Mat picture(cells.size(), CV_8UC3);
  for (int y = 0; y < cells.rows; ++y)
    for (int x = 0; x < cells.cols; ++x) {
      const uint8_t v = cells.at<uint8_t>(y, x);
      const uint8_t grey = v == kUnknownCell ? 205 : v >= occupied_threshold ? 90 : 254;
      picture.at<cv::Vec3b>(y, x) = {grey, grey, grey};
    }
  for (size_t k = 0; k < grids.size(); ++k) {
    const cv::Mat w = warpInto(grids[k], merged);
    picture.setTo(colours[k % 6], (w >= occupied_threshold) & (w != kUnknownCell));
  }
  cv::Mat flipped;
  cv::flip(picture, flipped, 0);  // row 0 at the top is the largest y
  return flipped;
}

}  // namespace merging
}  // namespace fleet_mapping
