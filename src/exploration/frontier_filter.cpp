#include "fleet_mapping/exploration/frontier_filter.h"

#include <algorithm>
#include <cmath>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace exploration {
namespace {

constexpr int kRays = 72;  // one per 5 degrees

bool nearObstacle(const OccupancyGridData& g, const Eigen::Vector2i& c, double radius) {
  const int r = static_cast<int>(std::ceil(radius / g.resolution));
  for (int y = c.y() - r; y <= c.y() + r; ++y)
    for (int x = c.x() - r; x <= c.x() + r; ++x)
      if ((x - c.x()) * (x - c.x()) + (y - c.y()) * (y - c.y()) <= r * r && g.inside(x, y) && isOccupied(g.at(x, y)))
        return true;
  return false;
}

// The frontier cell nearest p within radius that is clear of obstacles by clearance; false when there is none
// (the place is known now, or its frontier is all cramped: a point by a door's frame moves to the door's middle).
bool nearestClearFrontierCell(const OccupancyGridData& g, const Eigen::Vector2d& p, double radius, double clearance,
                              Eigen::Vector2i& out) {
  const Eigen::Vector2i c = g.cellOf(p);
  const int r = static_cast<int>(std::ceil(radius / g.resolution));
  double best = 1e300;
  for (int y = c.y() - r; y <= c.y() + r; ++y)
    for (int x = c.x() - r; x <= c.x() + r; ++x) {
      const double d2 = static_cast<double>((x - c.x()) * (x - c.x()) + (y - c.y()) * (y - c.y()));
      if (d2 <= r * r && d2 < best && isFrontierCell(g, x, y) && !nearObstacle(g, {x, y}, clearance)) best = d2, out = {x, y};
    }
  return best < 1e300;
}

// Greedy clusters: each point joins the first cluster whose mean is within radius.
std::vector<Eigen::Vector2d> clusterMeans(const std::vector<Eigen::Vector2d>& points, double radius) {
  std::vector<Eigen::Vector2d> sum;
  std::vector<int> count;
  for (const Eigen::Vector2d& p : points) {
    if (!p.allFinite()) continue;
    size_t k = 0;
    while (k < sum.size() && (sum[k] / count[k] - p).norm() > radius) ++k;
    if (k == sum.size()) sum.push_back(Eigen::Vector2d::Zero()), count.push_back(0);
    sum[k] += p, ++count[k];
  }
  for (size_t k = 0; k < sum.size(); ++k) sum[k] /= count[k];
  return sum;
}

}  // namespace

void FilterSettings::validate() const {
  require(cluster_radius > 0.0, "filter cluster_radius", "must be > 0 m");
  require(robot_radius >= 0.0, "filter robot_radius", "must be >= 0 m");
  require(sensor_range > 0.0 && sensor_range < 50.0, "filter sensor_range", "must be in (0, 50) m");
  require(camera_fov_deg > 0.0 && camera_fov_deg <= 360.0, "filter camera_fov_deg", "must be in (0, 360]");
  require(min_gain >= 0.0, "filter min_gain", "must be >= 0 m2");
}

double informationGain(const OccupancyGridData& g, const Eigen::Vector2d& p, const FilterSettings& s) {
  std::array<double, kRays> ray{};  // unknown cells met along each ray
  const int steps = static_cast<int>(s.sensor_range / g.resolution);
  for (int k = 0; k < kRays; ++k) {
    const double a = 2.0 * M_PI * k / kRays;
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    for (int i = 1; i <= steps; ++i) {
      const Eigen::Vector2i c = g.cellOf(p + d * (i * g.resolution));
      if (!g.inside(c.x(), c.y())) break;
      const int8_t v = g.at(c.x(), c.y());
      if (isOccupied(v)) break;
      if (isUnknown(v)) ray[k] += i;  // a ray's cell at range i stands for a sector cell's share of area ~ i
    }
  }
  const int window = std::max(1, static_cast<int>(std::lround(s.camera_fov_deg / 360.0 * kRays)));
  double best = 0.0;
  for (int k = 0; k < kRays; ++k) {
    double sum = 0.0;
    for (int j = 0; j < window; ++j) sum += ray[(k + j) % kRays];
    best = std::max(best, sum);
  }
  return best * (2.0 * M_PI / kRays) * g.resolution * g.resolution;  // sum of i * dr * (i dr dtheta)
}

std::vector<Frontier> filterFrontiers(const OccupancyGridData& g, const std::vector<Eigen::Vector2d>& points,
                                      const FilterSettings& s) {
  std::vector<Frontier> out;
  if (g.width <= 0 || g.height <= 0 || g.data.size() != g.cells()) return out;
  for (const Eigen::Vector2d& mean : clusterMeans(points, s.cluster_radius)) {
    Eigen::Vector2i cell;
    if (!nearestClearFrontierCell(g, mean, s.cluster_radius, s.robot_radius, cell)) continue;
    Frontier f;
    f.point = g.centreOf(cell);
    f.gain = informationGain(g, f.point, s);
    if (f.gain >= s.min_gain) out.push_back(f);
  }
  return out;
}

}  // namespace exploration
}  // namespace fleet_mapping
