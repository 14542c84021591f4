#include "fleet_mapping/sim/depth_camera.h"

#include <cmath>
#include <limits>
#include <random>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace sim {

void DepthCameraSettings::validate() const {
  require(width > 0 && width <= 4096, "width", "must be in 1..4096 pixels");
  require(height > 0 && height <= 4096, "height", "must be in 1..4096 pixels");
  require(hfov_deg > 1.0 && hfov_deg < 179.0, "hfov_deg", "must be in (1, 179) degrees");
  require(min_depth > 0.0, "min_depth", "must be > 0 m");
  require(max_depth > min_depth, "max_depth", "must be > min_depth");
  require(rate_hz > 0.0 && rate_hz <= 200.0, "rate_hz", "must be in (0, 200] Hz");
  require(noise_sigma_base >= 0.0 && noise_sigma_quadratic >= 0.0, "noise_sigma_*", "must be >= 0");
  require(baseline > 0.0, "baseline", "must be > 0 m");
  require(disparity_subpixel > 0.0, "disparity_subpixel", "must be > 0");
}

PinholeIntrinsics intrinsicsFor(const DepthCameraSettings& s) {
  PinholeIntrinsics k;
  k.width = s.width;
  k.height = s.height;
  k.fx = 0.5 * s.width / std::tan(0.5 * s.hfov_deg * M_PI / 180.0);
  k.fy = k.fx;  // square pixels
  k.cx = 0.5 * (s.width - 1);
  k.cy = 0.5 * (s.height - 1);
  return k;
}

DepthCamera::DepthCamera(const DepthCameraSettings& settings) : s_(settings) {
  s_.validate();
  k_ = intrinsicsFor(s_);
  for (int u = 0; u < k_.width; ++u) x_.push_back((u - k_.cx) / k_.fx);
  for (int v = 0; v < k_.height; ++v) y_.push_back((v - k_.cy) / k_.fy);
}

// Level: the optical y axis (down) points straight down, so image columns are vertical planes.
bool DepthCamera::isLevel(const Eigen::Isometry3d& T) {
  return (T.linear().col(1) - Eigen::Vector3d(0, 0, -1)).norm() < 1e-9;
}

DepthImage DepthCamera::render(const RayCaster& scene, const Eigen::Isometry3d& T, uint64_t seed,
                               const std::vector<Prism>& extra) const {
  if (!isLevel(T)) return renderPerRay(scene, T, seed, extra);
  DepthImage img(k_.width, k_.height);
  renderLevel(scene, T, extra, img);
  finish(img, seed);
  return img;
}

void DepthCamera::renderLevel(const RayCaster& scene, const Eigen::Isometry3d& T, const std::vector<Prism>& extra,
                              DepthImage& img) const {
  const Eigen::Vector3d o = T.translation(), cx = T.linear().col(0), cz = T.linear().col(2);
  std::vector<double> slopes(k_.height), h;
  for (int u = 0; u < k_.width; ++u) {
    const Eigen::Vector3d dir = x_[u] * cx + cz;  // horizontal part of every ray in this column
    const double n = dir.head<2>().norm();
    const Eigen::Vector2d unit = dir.head<2>() / n;
    for (int v = 0; v < k_.height; ++v) slopes[v] = -y_[v] / n;
    scene.castColumn(o, unit, slopes, s_.max_depth * n, extra, h);
    for (int v = 0; v < k_.height; ++v) img.at(u, v) = static_cast<float>(h[v] / n);  // depth = h / n
  }
}

DepthImage DepthCamera::renderPerRay(const RayCaster& scene, const Eigen::Isometry3d& T, uint64_t seed,
                                     const std::vector<Prism>& extra) const {
  DepthImage img(k_.width, k_.height);
  const Eigen::Vector3d o = T.translation();
  for (int v = 0; v < k_.height; ++v) {
    for (int u = 0; u < k_.width; ++u) {
      const Eigen::Vector3d ray(x_[u], y_[v], 1.0);
      const double len = ray.norm();
      const double t = scene.cast(o, T.linear() * ray / len, s_.max_depth * len, extra);
      img.at(u, v) = static_cast<float>(t / len);
    }
  }
  finish(img, seed);
  return img;
}

void DepthCamera::finish(DepthImage& img, uint64_t seed) const {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> gauss(0.0f, 1.0f);
  const double fb = k_.fx * s_.baseline;  // disparity (px) = fb / depth
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (float& d : img.depth) {
    if (!std::isfinite(d) || d < s_.min_depth || d > s_.max_depth) {
      d = nan;
      continue;
    }
    double z = d;
    if (s_.noise) z += (s_.noise_sigma_base + s_.noise_sigma_quadratic * (z - 0.4) * (z - 0.4)) * gauss(rng);
    if (s_.quantise && z > 0.0) z = fb / (std::round(fb / z * s_.disparity_subpixel) / s_.disparity_subpixel);
    d = (z >= s_.min_depth && z <= s_.max_depth) ? static_cast<float>(z) : nan;
  }
}

}  // namespace sim
}  // namespace fleet_mapping
