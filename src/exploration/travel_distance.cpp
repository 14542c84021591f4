#include "fleet_mapping/exploration/travel_distance.h"

#include <opencv2/imgproc.hpp>
#include <algorithm>
#include <queue>

#include "fleet_mapping/exploration/frontier.h"

namespace fleet_mapping {
namespace exploration {

namespace {

// Cells farther than radius from every cell blocked(v) holds for (and not blocked themselves).
template <class Blocked>
std::vector<uint8_t> clearOf(const OccupancyGridData& g, double radius, Blocked blocked) {
  std::vector<uint8_t> out(g.cells(), 0);
  if (g.cells() == 0 || g.data.size() != g.cells()) return out;
  cv::Mat open(g.height, g.width, CV_8U);  // 0 where blocked: the distance transform measures to those
  for (size_t i = 0; i < g.cells(); ++i) open.data[i] = blocked(g.data[i]) ? 0 : 255;
  cv::Mat dist;
  cv::distanceTransform(open, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const float need = static_cast<float>(radius / g.resolution);
  for (size_t i = 0; i < g.cells(); ++i) out[i] = !blocked(g.data[i]) && dist.at<float>(static_cast<int>(i)) > need;
  return out;
}

bool lineOfSight(const OccupancyGridData& g, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const int steps = std::max(1, static_cast<int>(std::ceil(2.0 * (b - a).norm() / g.resolution)));
  for (int i = 1; i < steps; ++i) {
    const Eigen::Vector2i c = g.cellOf(a + (b - a) * (static_cast<double>(i) / steps));
    if (g.inside(c.x(), c.y()) && isOccupied(g.at(c.x(), c.y()))) return false;
  }
  return true;
}

}  // namespace

std::vector<uint8_t> standableCells(const OccupancyGridData& g, double robot_radius) {
  return clearOf(g, robot_radius, [](int8_t v) { return isOccupied(v); });
}

std::vector<uint8_t> standableKnownCells(const OccupancyGridData& g, double robot_radius) {
  return clearOf(g, robot_radius, [](int8_t v) { return !isFree(v); });
}

std::vector<uint8_t> clearOfUnknown(const OccupancyGridData& g, double radius) {
  return clearOf(g, radius, [](int8_t v) { return v < 0; });
}

bool approachPoint(const OccupancyGridData& g, const std::vector<uint8_t>& standable, const Eigen::Vector2d& p,
                   double max_distance, Eigen::Vector2d& out, double min_distance, const std::vector<Eigen::Vector2d>& avoid,
                   double avoid_radius) {
  const auto avoided = [&](const Eigen::Vector2d& c) {
    return std::any_of(avoid.begin(), avoid.end(), [&](const Eigen::Vector2d& a) { return (a - c).norm() < avoid_radius; });
  };
  if (standable.size() != g.cells()) return false;
  const Eigen::Vector2i c = g.cellOf(p);
  const int n = static_cast<int>(std::ceil(max_distance / g.resolution));
  std::vector<std::pair<int, Eigen::Vector2i>> candidates;  // squared cell distance, cell
  for (int y = c.y() - n; y <= c.y() + n; ++y)
    for (int x = c.x() - n; x <= c.x() + n; ++x) {
      const int d2 = (x - c.x()) * (x - c.x()) + (y - c.y()) * (y - c.y());
      if (d2 <= n * n && g.inside(x, y) && standable[static_cast<size_t>(y) * g.width + x] && !avoided(g.centreOf({x, y})))
        candidates.push_back({d2, {x, y}});
    }
  std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const double m = min_distance / g.resolution;
  for (int pass = 0; pass < 2; ++pass)  // beyond min_distance first, then any
    for (const auto& [d2, cell] : candidates)
      if ((pass == 1 || d2 >= m * m) && lineOfSight(g, g.centreOf(cell), p)) return out = g.centreOf(cell), true;
  return false;
}

bool stillApproaches(const OccupancyGridData& g, const std::vector<uint8_t>& standable, const Eigen::Vector2d& at,
                     const Eigen::Vector2d& p, double max_distance) {
  const Eigen::Vector2i c = g.cellOf(at);
  return standable.size() == g.cells() && g.inside(c.x(), c.y()) && standable[static_cast<size_t>(c.y()) * g.width + c.x()] &&
         (at - p).norm() <= max_distance && lineOfSight(g, at, p);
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
