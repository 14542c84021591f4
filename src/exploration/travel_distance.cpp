#include "fleet_mapping/exploration/travel_distance.h"

#include <opencv2/imgproc.hpp>
#include <queue>

#include "fleet_mapping/exploration/frontier.h"

namespace fleet_mapping {
namespace exploration {

std::vector<uint8_t> standableCells(const OccupancyGridData& g, double robot_radius) {
  std::vector<uint8_t> out(g.cells(), 0);
  if (g.cells() == 0 || g.data.size() != g.cells()) return out;
  cv::Mat open(g.height, g.width, CV_8U);  // 0 at obstacles: the distance transform measures to them
  for (size_t i = 0; i < g.cells(); ++i) open.data[i] = isOccupied(g.data[i]) ? 0 : 255;
  cv::Mat dist;
  cv::distanceTransform(open, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const float need = static_cast<float>(robot_radius / g.resolution);
  for (size_t i = 0; i < g.cells(); ++i) out[i] = !isOccupied(g.data[i]) && dist.at<float>(static_cast<int>(i)) > need;
  return out;
}

TravelDistance::TravelDistance(const OccupancyGridData& g, const std::vector<uint8_t>& standable,
                               const Eigen::Vector2d& from, double escape_radius)
    : geometry_(g), metres_(g.cells(), std::numeric_limits<float>::infinity()) {
  const Eigen::Vector2i s = g.cellOf(from);
  if (!g.inside(s.x(), s.y()) || standable.size() != g.cells()) return;
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const int start = s.y() * g.width + s.x();
  metres_[start] = 0.0f;
  open.push({0.0f, start});
  const float res = static_cast<float>(g.resolution), diag = res * static_cast<float>(M_SQRT2);
  const int escape = static_cast<int>(std::ceil(escape_radius / g.resolution));
  // Standable cells, and near the start any that is not occupied: a robot pressed against a wall can leave it.
  auto passable = [&](int x, int y) {
    const int i = y * g.width + x;
    return standable[i] || (!isOccupied(g.data[i]) && (x - s.x()) * (x - s.x()) + (y - s.y()) * (y - s.y()) <= escape * escape);
  };
  while (!open.empty()) {
    const auto [d, c] = open.top();
    open.pop();
    if (d > metres_[c]) continue;
    const int cx = c % g.width, cy = c / g.width;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = cx + dx, y = cy + dy;
        if ((!dx && !dy) || !g.inside(x, y) || !passable(x, y)) continue;
        if (dx && dy && (!passable(x, cy) || !passable(cx, y))) continue;
        const float nd = d + (dx && dy ? diag : res);
        if (nd < metres_[y * g.width + x]) metres_[y * g.width + x] = nd, open.push({nd, y * g.width + x});
      }
  }
}

double TravelDistance::to(const Eigen::Vector2d& p) const {
  const Eigen::Vector2i c = geometry_.cellOf(p);
  if (!geometry_.inside(c.x(), c.y())) return kUnreachable;
  const float m = metres_[static_cast<size_t>(c.y()) * geometry_.width + c.x()];
  return std::isfinite(m) ? m : kUnreachable;
}

}  // namespace exploration
}  // namespace fleet_mapping
