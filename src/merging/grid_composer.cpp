#include "fleet_mapping/merging/grid_composer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "fleet_mapping/merging/grid_image.h"

namespace fleet_mapping {
namespace merging {
namespace {

Eigen::Vector2d apply(const Pose2D& T, const Eigen::Vector2d& p) {
  const double c = std::cos(T.yaw), s = std::sin(T.yaw);
  return {T.x + c * p.x() - s * p.y(), T.y + s * p.x() + c * p.y()};
}

// Global-frame bounds of a placed grid's corners.
void extend(const PlacedGrid& pg, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
  const OccupancyGridData& g = *pg.grid;
  const Eigen::Vector2d size(g.width * g.resolution, g.height * g.resolution);
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d c = apply(pg.global_T_grid, g.origin + Eigen::Vector2d(k & 1 ? size.x() : 0, k & 2 ? size.y() : 0));
    lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
  }
}

// Pixels of the output -> pixels of the grid (warpAffine's inverse map); pixel centres at integers.
cv::Matx23d outputToGrid(const PlacedGrid& pg, const Eigen::Vector2d& origin, double r) {
  const OccupancyGridData& g = *pg.grid;
  const Pose2D inv = inverse(pg.global_T_grid);
  const double c = std::cos(inv.yaw), s = std::sin(inv.yaw), k = r / g.resolution;
  // grid pixel = (inv(origin + r (u + 0.5)) - g.origin) / g.res - 0.5
  const Eigen::Vector2d base = (apply(inv, origin + Eigen::Vector2d(0.5 * r, 0.5 * r)) - g.origin) / g.resolution -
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
  const int w = static_cast<int>(std::ceil((hi.x() - lo.x()) / r - 1e-9)), h = static_cast<int>(std::ceil((hi.y() - lo.y()) / r - 1e-9));
  std::vector<cv::Mat> warped;
  for (const auto& pg : grids) {
    cv::Mat out;
    cv::warpAffine(cellImage(*pg.grid), out, cv::Mat(outputToGrid(pg, lo, r)), cv::Size(w, h),
                   cv::INTER_NEAREST | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT, cv::Scalar(kUnknownCell));
    warped.push_back(out);
  }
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

}  // namespace merging
}  // namespace fleet_mapping
