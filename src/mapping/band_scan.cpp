#include "fleet_mapping/mapping/band_scan.h"

#include <cmath>
#include <limits>

namespace fleet_mapping {
namespace mapping {
namespace {

// atan2 to ~1e-5 rad, several times faster than std::atan2 (bins are 1.7e-3 rad wide).
inline float fastAtan2(float y, float x) {
  const float ax = std::abs(x), ay = std::abs(y);
  const float mn = std::min(ax, ay), mx = std::max(ax, ay);
  if (mx == 0.0f) return 0.0f;
  const float a = mn / mx, s = a * a;
  float r = a * (0.9998660f + s * (-0.3302995f + s * (0.1801410f + s * (-0.0851330f + s * 0.0208351f))));
  if (ay > ax) r = 1.57079637f - r;
  if (x < 0.0f) r = 3.14159274f - r;
  return y < 0.0f ? -r : r;
}

}  // namespace

BandScan buildBandScan(const PointView& cloud, const Eigen::Isometry3d& T, const MapperSettings& s) {
  BandScan scan;
  scan.step = s.bearing_step;
  const size_t bins = static_cast<size_t>(std::ceil(2.0 * M_PI / s.bearing_step));
  scan.hit.assign(bins, std::numeric_limits<float>::infinity());
  scan.floor.assign(bins, 0.0f);
  scan.hit_xy.assign(bins, Eigen::Vector2f::Zero());
  scan.origin = T.translation().head<2>();
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  const float lo = static_cast<float>(s.floor_clearance), hi = static_cast<float>(s.robot_height);
  const float min_r2 = static_cast<float>(s.min_range * s.min_range);
  const float inv_step = static_cast<float>(1.0 / s.bearing_step);
  struct Obstacle {
    uint32_t bin;
    float r, x, y;
  };
  thread_local std::vector<Obstacle> obstacles;
  obstacles.clear();
  for (size_t i = 0; i < cloud.count; ++i) {
    const Eigen::Vector3f p = cloud.at(i);
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) {
      ++scan.invalid_points;
      continue;
    }
    const Eigen::Vector3f w = R * p + t;
    const float dx = w.x() - t.x(), dy = w.y() - t.y(), r2 = dx * dx + dy * dy;
    if (r2 < min_r2 || w.z() > hi || w.z() < -lo) continue;  // the robot itself, overhangs, drops
    size_t bin = static_cast<size_t>((fastAtan2(dy, dx) + static_cast<float>(M_PI)) * inv_step);
    if (bin >= bins) bin = bins - 1;
    const float r = std::sqrt(r2);
    if (w.z() >= lo) {
      ++scan.obstacle_points;
      obstacles.push_back({static_cast<uint32_t>(bin), r, w.x(), w.y()});
      if (r < scan.hit[bin]) scan.hit[bin] = r;
    } else {
      ++scan.floor_points;
      if (r > scan.floor[bin]) scan.floor[bin] = r;
    }
  }
  // Second pass: average the points within 3 sigma of the nearest one in each bin.
  thread_local std::vector<float> sum_r, sum_x, sum_y;
  thread_local std::vector<uint32_t> n;
  sum_r.assign(bins, 0.0f), sum_x.assign(bins, 0.0f), sum_y.assign(bins, 0.0f), n.assign(bins, 0);
  for (const Obstacle& o : obstacles) {
    const float near = scan.hit[o.bin], d = near - 0.4f;
    const float window = 3.0f * (static_cast<float>(s.range_noise_base) + static_cast<float>(s.range_noise_quadratic) * d * d);
    if (o.r > near + window) continue;
    sum_r[o.bin] += o.r, sum_x[o.bin] += o.x, sum_y[o.bin] += o.y, ++n[o.bin];
  }
  for (size_t b = 0; b < bins; ++b) {
    if (n[b] == 0) continue;
    scan.hit[b] = sum_r[b] / n[b];
    scan.hit_xy[b] = Eigen::Vector2f(sum_x[b] / n[b], sum_y[b] / n[b]);
  }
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
