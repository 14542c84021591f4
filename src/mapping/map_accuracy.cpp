#include "fleet_mapping/mapping/map_accuracy.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace fleet_mapping {
namespace mapping {
namespace {

// Distance (cells) from every cell of `grid` to the nearest cell where pred holds, on grid's raster.
template <class Pred>
cv::Mat distanceTo(const OccupancyGridData& grid, Pred pred) {
  cv::Mat mask(grid.height, grid.width, CV_8U);
  for (int y = 0; y < grid.height; ++y)
    for (int x = 0; x < grid.width; ++x) mask.at<uint8_t>(y, x) = pred(grid.at(x, y)) ? 0 : 255;
  cv::Mat dist;
  cv::distanceTransform(mask, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  return dist;
}

}  // namespace

MapAccuracy evaluateMap(const OccupancyGridData& map, const OccupancyGridData& truth, int tol) {
  MapAccuracy a;
  if (map.width == 0 || truth.width == 0) return a;
  // Cell offset of the map inside the truth raster (resolutions are equal).
  const int ox = static_cast<int>(std::lround((map.origin.x() - truth.origin.x()) / truth.resolution));
  const int oy = static_cast<int>(std::lround((map.origin.y() - truth.origin.y()) / truth.resolution));
  const cv::Mat to_truth_occ = distanceTo(truth, [](int8_t v) { return v >= 50; });
  const cv::Mat to_map_occ = distanceTo(map, [](int8_t v) { return v >= 50; });
  const cv::Mat to_map_known = distanceTo(map, [](int8_t v) { return v >= 0; });
  size_t precise = 0, recalled = 0, covered = 0;
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      const int8_t m = map.at(x, y);
      const int tx = x + ox, ty = y + oy;
      const bool in_truth = truth.inside(tx, ty);
      if (m >= 50) {
        ++a.mapped_occupied;
        precise += in_truth && to_truth_occ.at<float>(ty, tx) <= tol;
      }
    }
  }
  for (int ty = 0; ty < truth.height; ++ty) {
    for (int tx = 0; tx < truth.width; ++tx) {
      const int8_t t = truth.at(tx, ty);
      const int x = tx - ox, y = ty - oy;
      const bool in_map = map.inside(x, y);
      if (t == 0) {
        ++a.truth_free;
        covered += in_map && map.at(x, y) >= 0;
      } else if (t >= 50 && in_map && to_map_known.at<float>(y, x) <= tol) {
        ++a.truth_occupied_observed;
        recalled += to_map_occ.at<float>(y, x) <= tol;
      }
    }
  }
  a.precision = a.mapped_occupied ? static_cast<double>(precise) / a.mapped_occupied : 0.0;
  a.recall = a.truth_occupied_observed ? static_cast<double>(recalled) / a.truth_occupied_observed : 0.0;
  a.coverage = a.truth_free ? static_cast<double>(covered) / a.truth_free : 0.0;
  const double fp = static_cast<double>(a.mapped_occupied - precise);
  const double fn = static_cast<double>(a.truth_occupied_observed - recalled);
  a.iou = precise + fp + fn > 0 ? precise / (precise + fp + fn) : 0.0;
  return a;
}

}  // namespace mapping
}  // namespace fleet_mapping
