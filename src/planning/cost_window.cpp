#include "fleet_mapping/planning/cost_window.h"

#include <algorithm>
#include <cmath>
#include <Eigen/Core>
#include <opencv2/imgproc.hpp>

namespace fleet_mapping {
namespace planning {
namespace {

// Distance in cells from each cell of [x0, x1) x [y0, y1) to the nearest cell the predicate picks.
template <class IsSource>
cv::Mat distanceTo(const OccupancyGridData& g, int x0, int y0, int x1, int y1, IsSource is_source) {
  cv::Mat mask(y1 - y0, x1 - x0, CV_8U);
  for (int y = y0; y < y1; ++y) {
    uint8_t* row = mask.ptr<uint8_t>(y - y0);
    const int8_t* src = &g.data[static_cast<size_t>(y) * g.width];
    for (int x = x0; x < x1; ++x) row[x - x0] = is_source(src[x]) ? 0 : 255;
  }
  cv::Mat dist;
  cv::distanceTransform(mask, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);  // exact, and OpenCV's fastest
  return dist;
}

cv::Mat obstacleDistance(const OccupancyGridData& g, const PlannerSettings& s, int x0, int y0, int x1, int y1) {
  return distanceTo(g, x0, y0, x1, y1,
                    [&](int8_t v) { return v >= s.occupied_threshold || (v < 0 && !s.unknown_traversable); });
}

// Distance to unseen space, when it costs extra and the region has some; else empty.
cv::Mat unknownDistance(const OccupancyGridData& g, const PlannerSettings& s, int x0, int y0, int x1, int y1) {
  if (s.unknown_cost <= 0 || !s.unknown_traversable) return {};
  bool any = false;
  for (int y = y0; y < y1 && !any; ++y)
    for (int x = x0; x < x1 && !any; ++x) any = g.data[static_cast<size_t>(y) * g.width + x] < 0;
  return any ? distanceTo(g, x0, y0, x1, y1, [](int8_t v) { return v < 0; }) : cv::Mat();
}

}  // namespace

CostWindow::CostWindow(const OccupancyGridData& g, int x0, int y0, int x1, int y1, const PlannerSettings& s) {
  x0_ = std::max(0, x0), y0_ = std::max(0, y0);
  w_ = std::min(g.width, x1) - x0_, h_ = std::min(g.height, y1) - y0_;
  w_ = std::max(0, w_), h_ = std::max(0, h_);
  // Obstacles within reach of the window's border count too: inflate over a margin around it.
  const int reach = static_cast<int>(std::ceil((s.robot_radius + s.clearance) / g.resolution)) + 1;
  const int mx0 = std::max(0, x0_ - reach), my0 = std::max(0, y0_ - reach);
  const int mx1 = std::min(g.width, x0_ + w_ + reach), my1 = std::min(g.height, y0_ + h_ + reach);
  const cv::Mat dist = obstacleDistance(g, s, mx0, my0, mx1, my1);
  const cv::Mat unseen = unknownDistance(g, s, mx0, my0, mx1, my1);  // same region as dist
  // Cost by distance (in quarter cells) from one table.
  const float r = static_cast<float>(s.robot_radius / g.resolution), c = static_cast<float>(s.clearance / g.resolution);
  std::vector<uint8_t> lut(static_cast<size_t>(std::ceil(4.0f * (r + c))) + 2);
  for (size_t q = 0; q < lut.size(); ++q) {
    const float d = q == 0 ? 0.0f : (q - 1) / 4.0f;  // the bucket's nearest distance: errs towards blocked
    lut[q] = q == 0 ? kOccupied : d < r ? kInflated : (c <= 0.0f || d >= r + c) ? 0
           : static_cast<uint8_t>(std::lround(s.clearance_cost * (1.0f - (d - r) / c)));
  }
  const size_t last = lut.size() - 1;
  lut[last] = 0;
  cost_.assign(static_cast<size_t>(stride()) * (h_ + 2), kOccupied);
  const int unknown_cost = static_cast<int>(s.unknown_cost);
  for (int y = 0; y < h_; ++y) {
    const float* d = dist.ptr<float>(y + y0_ - my0) + (x0_ - mx0);
    const float* u = unseen.empty() ? nullptr : unseen.ptr<float>(y + y0_ - my0) + (x0_ - mx0);
    uint8_t* out = &cost_[static_cast<size_t>(y + 1) * stride() + 1];
    for (int x = 0; x < w_; ++x) {
      const size_t q = d[x] <= 0.0f ? 0 : std::min(last, static_cast<size_t>(d[x] * 4.0f) + 1);
      out[x] = lut[q];
      // The footprint would stand partly in space nobody has seen: dearer, so paths keep to known ground.
      if (u && u[x] < r && !blocked(out[x])) out[x] = static_cast<uint8_t>(out[x] + unknown_cost);
    }
  }
}

void CostWindow::allowEscapeFrom(const OccupancyGridData& g, const PlannerSettings& s, int gx, int gy,
                                 uint8_t surcharge) {
  if (!contains(gx, gy) || cost(gx, gy) != kInflated) return;
  // Exact distances around the start (escape is rare: computed here, not kept with every window).
  const int reach = 3 * (static_cast<int>(std::ceil(s.robot_radius / g.resolution)) + 2);
  const int rx0 = std::max(0, gx - 2 * reach), ry0 = std::max(0, gy - 2 * reach);
  const int rx1 = std::min(g.width, gx + 2 * reach + 1), ry1 = std::min(g.height, gy + 2 * reach + 1);
  const cv::Mat dist = obstacleDistance(g, s, rx0, ry0, rx1, ry1);
  auto distance = [&](int x, int y) { return dist.at<float>(y - ry0, x - rx0); };
  static const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  std::vector<Eigen::Vector2i> stack{{gx, gy}};
  cost_[index(gx, gy)] = surcharge;
  while (!stack.empty()) {
    const Eigen::Vector2i c = stack.back();
    stack.pop_back();
    for (int k = 0; k < 8; ++k) {
      const int x = c.x() + dx[k], y = c.y() + dy[k];
      if (!contains(x, y) || x < rx0 + reach || y < ry0 + reach || x >= rx1 - reach || y >= ry1 - reach) continue;
      if (cost(x, y) != kInflated || distance(x, y) <= distance(c.x(), c.y()) + 1e-3f) continue;
      cost_[index(x, y)] = surcharge;
      stack.emplace_back(x, y);
    }
  }
}

}  // namespace planning
}  // namespace fleet_mapping
