#include "fleet_mapping/mapping/band_scan.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>

namespace fleet_mapping {
namespace mapping {
namespace {

// Bearing bin of a direction without atan2: the "diamond angle" (0..4, monotonic in the true angle, one
// division) indexes a table of bins made once per bin width. Table steps are 1e-4 rad, bins 1.7e-3 rad.
class BinTable {
 public:
  explicit BinTable(double step) : step_(step), bins_(static_cast<size_t>(std::ceil(2.0 * M_PI / step))) {
    for (size_t i = 0; i < kSize; ++i) {
      const double da = 4.0 * (i + 0.5) / kSize;
      const double a = fromDiamond(da);  // -pi..pi
      table_[i] = static_cast<uint16_t>(std::min<size_t>(bins_ - 1, static_cast<size_t>((a + M_PI) / step)));
    }
  }
  double step() const { return step_; }
  size_t bins() const { return bins_; }
  uint32_t bin(float dx, float dy) const {
    const float ax = std::abs(dx), ay = std::abs(dy), sum = ax + ay;
    if (sum <= 0.0f) return table_[0];
    const float q = dy / sum;  // -1..1 within a half plane
    const float da = dx >= 0.0f ? (dy >= 0.0f ? q : 4.0f + q) : 2.0f - q;
    return table_[std::min<size_t>(kSize - 1, static_cast<size_t>(da * (kSize / 4)))];
  }

 private:
  static constexpr size_t kSize = 1 << 16;
  static double fromDiamond(double da) {  // inverse of the mapping in bin()
    double x, y;
    if (da < 1.0) x = 1.0 - da, y = da;
    else if (da < 2.0) x = 1.0 - da, y = 2.0 - da;
    else if (da < 3.0) x = da - 3.0, y = 2.0 - da;
    else x = da - 3.0, y = da - 4.0;
    return std::atan2(y, x);
  }
  double step_;
  size_t bins_;
  std::array<uint16_t, kSize> table_;
};

const BinTable& binTable(double step) {
  thread_local std::unique_ptr<BinTable> t;
  if (!t || t->step() != step) t = std::make_unique<BinTable>(step);
  return *t;
}

struct Obstacle {
  uint32_t bin;
  float r2, x, y;
};

// First pass: classify points into floor / band, nearest obstacle and farthest floor per bin (squared ranges).
void firstPass(const PointView& cloud, const Eigen::Isometry3d& T, const MapperSettings& s, const BinTable& table,
               BandScan& scan, std::vector<Obstacle>& obstacles) {
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  const float lo = static_cast<float>(s.floor_clearance), hi = static_cast<float>(s.robot_height);
  const float min_r2 = static_cast<float>(s.min_range * s.min_range);
  for (size_t i = 0; i < cloud.count; ++i) {
    const Eigen::Vector3f p = cloud.at(i);
    if (!(std::abs(p.x()) < 1e6f && std::abs(p.y()) < 1e6f && std::abs(p.z()) < 1e6f)) {  // NaN, inf, absurd
      ++scan.invalid_points;
      continue;
    }
    const float z = R.row(2).dot(p) + t.z();
    if (z > hi || z < -lo) continue;  // overhangs the robot passes under, drops
    const float dx = R.row(0).dot(p), dy = R.row(1).dot(p), r2 = dx * dx + dy * dy;
    if (r2 < min_r2) continue;  // the robot itself
    const uint32_t bin = table.bin(dx, dy);
    if (z >= lo) {
      ++scan.obstacle_points;
      obstacles.push_back({bin, r2, dx + t.x(), dy + t.y()});
      scan.hit[bin] = std::min(scan.hit[bin], r2);
    } else {
      ++scan.floor_points;
      scan.floor[bin] = std::max(scan.floor[bin], r2);
    }
  }
}

float sigmaAt(const MapperSettings& s, float range) {
  const float d = range - 0.4f;
  return static_cast<float>(s.range_noise_base + s.range_noise_quadratic * d * d);
}

// Per bin, the mean of the obstacle points whose squared range lies in [lo2, hi2] (bins with none keep hit).
void meanInWindows(const std::vector<Obstacle>& obstacles, const std::vector<float>& lo2, const std::vector<float>& hi2,
                   BandScan& scan) {
  const size_t bins = scan.hit.size();
  thread_local std::vector<float> sum_r, sum_x, sum_y;
  thread_local std::vector<uint32_t> n;
  sum_r.assign(bins, 0.0f), sum_x.assign(bins, 0.0f), sum_y.assign(bins, 0.0f), n.assign(bins, 0);
  for (const Obstacle& o : obstacles) {
    if (o.r2 < lo2[o.bin] || o.r2 > hi2[o.bin]) continue;
    sum_r[o.bin] += std::sqrt(o.r2), sum_x[o.bin] += o.x, sum_y[o.bin] += o.y, ++n[o.bin];
  }
  for (size_t b = 0; b < bins; ++b) {
    if (n[b] == 0) continue;
    scan.hit[b] = sum_r[b] / n[b];
    scan.hit_xy[b] = Eigen::Vector2f(sum_x[b] / n[b], sum_y[b] / n[b]);
  }
}

// Second pass: per bin, the mean of the obstacle points within 3 sigma of the nearest one; then (recentre_sigmas)
// the mean of those within that many sigma either side of it.
void secondPass(const MapperSettings& s, const std::vector<Obstacle>& obstacles, BandScan& scan) {
  const size_t bins = scan.hit.size();
  thread_local std::vector<float> lo2, hi2;
  lo2.assign(bins, 0.0f), hi2.assign(bins, -1.0f);  // an empty window for bins without obstacles
  for (size_t b = 0; b < bins; ++b) {
    scan.floor[b] = std::sqrt(scan.floor[b]);
    if (!std::isfinite(scan.hit[b])) continue;
    const float near = std::sqrt(scan.hit[b]), far = near + 3.0f * sigmaAt(s, near);
    lo2[b] = scan.hit[b], hi2[b] = far * far;
  }
  meanInWindows(obstacles, lo2, hi2, scan);
  if (s.recentre_sigmas <= 0.0) return;
  for (size_t b = 0; b < bins; ++b) {
    if (!(hi2[b] >= 0.0f)) continue;
    const float m = scan.hit[b], w = static_cast<float>(s.recentre_sigmas) * sigmaAt(s, m), lo = std::max(0.0f, m - w);
    lo2[b] = lo * lo, hi2[b] = (m + w) * (m + w);
  }
  meanInWindows(obstacles, lo2, hi2, scan);
}

}  // namespace

BandScan buildBandScan(const PointView& cloud, const Eigen::Isometry3d& T, const MapperSettings& s) {
  const BinTable& table = binTable(s.bearing_step);
  BandScan scan;
  scan.step = s.bearing_step;
  scan.hit.assign(table.bins(), std::numeric_limits<float>::infinity());
  scan.floor.assign(table.bins(), 0.0f);
  scan.hit_xy.assign(table.bins(), Eigen::Vector2f::Zero());
  scan.origin = T.translation().head<2>();
  thread_local std::vector<Obstacle> obstacles;
  obstacles.clear();
  firstPass(cloud, T, s, table, scan, obstacles);
  secondPass(s, obstacles, scan);
  return scan;
}

Eigen::Vector2d BandScan::along(size_t bin, double r) const {
  const double a = bearing(bin);
  return origin + r * Eigen::Vector2d(std::cos(a), std::sin(a));
}

std::vector<Eigen::Vector2d> BandScan::hitPoints(double max_range) const {
  std::vector<Eigen::Vector2d> pts;
  for (size_t i = 0; i < hit.size(); ++i)
    if (hit[i] <= max_range) pts.push_back(hit_xy[i].cast<double>());
  return pts;
}

BandScan BandScan::transformed(double dx, double dy, double dtheta) const {
  BandScan out = *this;
  const double c = std::cos(dtheta), s = std::sin(dtheta);
  out.origin = Eigen::Vector2d(c * origin.x() - s * origin.y() + dx, s * origin.x() + c * origin.y() + dy);
  out.angle0 = angle0 + dtheta;
  const float cf = static_cast<float>(c), sf = static_cast<float>(s);
  for (size_t i = 0; i < hit.size(); ++i) {
    if (!std::isfinite(hit[i])) continue;
    const Eigen::Vector2f& p = hit_xy[i];
    out.hit_xy[i] = Eigen::Vector2f(cf * p.x() - sf * p.y() + static_cast<float>(dx), sf * p.x() + cf * p.y() + static_cast<float>(dy));
  }
  return out;
}

}  // namespace mapping
}  // namespace fleet_mapping
