#include "fleet_mapping/planning/cost_window.h"

#include <algorithm>
#include <cmath>
#include <Eigen/Core>
#include <opencv2/imgproc.hpp>

namespace fleet_mapping {
namespace planning {
namespace {

// Distance in cells from each cell of [x0, x1) x [y0, y1) to the nearest obstacle cell of that region.
cv::Mat obstacleDistance(const OccupancyGridData& g, const PlannerSettings& s, int x0, int y0, int x1, int y1) {
  cv::Mat free_mask(y1 - y0, x1 - x0, CV_8U);
  for (int y = y0; y < y1; ++y) {
    uint8_t* row = free_mask.ptr<uint8_t>(y - y0);
    const int8_t* src = &g.data[static_cast<size_t>(y) * g.width];
    for (int x = x0; x < x1; ++x) {
      const int8_t v = src[x];
      row[x - x0] = (v >= s.occupied_threshold || (v < 0 && !s.unknown_traversable)) ? 0 : 255;
    }
  }
  cv::Mat dist;
  cv::distanceTransform(free_mask, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);  // exact, and OpenCV's fastest
  return dist;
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
  for (int y = 0; y < h_; ++y) {
    const float* d = dist.ptr<float>(y + y0_ - my0) + (x0_ - mx0);
    uint8_t* out = &cost_[static_cast<size_t>(y + 1) * stride() + 1];
    for (int x = 0; x < w_; ++x) {
      const size_t q = d[x] <= 0.0f ? 0 : std::min(last, static_cast<size_t>(d[x] * 4.0f) + 1);
      out[x] = lut[q];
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
