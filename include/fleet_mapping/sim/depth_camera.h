#pragma once
// A simulated structured-light RGB-D camera (Kinect-like): pinhole model, depth noise growing with the
// square of distance, depth quantised through disparity. Depth in metres along the optical axis.
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "fleet_mapping/common/depth_image.h"
#include "fleet_mapping/common/pinhole.h"
#include "fleet_mapping/sim/ray_caster.h"

namespace fleet_mapping {
namespace sim {

struct DepthCameraSettings {
  int width = 640;
  int height = 480;
  double hfov_deg = 57.0;      // horizontal field of view
  double min_depth = 0.4;      // nearer returns are dropped (m)
  double max_depth = 10.0;     // farther returns are dropped (m); beyond ~4 m the data is noisy
  double rate_hz = 15.0;
  bool noise = true;
  double noise_sigma_base = 0.0012;       // sigma(z) = base + quadratic * (z - 0.4)^2, metres
  double noise_sigma_quadratic = 0.0019;  // after Nguyen et al. 2012 (Kinect axial noise)
  bool quantise = true;
  double baseline = 0.075;         // projector-camera baseline (m)
  double disparity_subpixel = 8.0;  // disparity resolution: 1/8 pixel

  void validate() const;  // throws SettingsError naming the field
};

PinholeIntrinsics intrinsicsFor(const DepthCameraSettings& s);

class DepthCamera {
 public:
  explicit DepthCamera(const DepthCameraSettings& settings);

  const PinholeIntrinsics& intrinsics() const { return k_; }
  const DepthCameraSettings& settings() const { return s_; }

  // Renders the scene seen from world_T_optical (optical frame: z forward, x right, y down). The same seed
  // gives the same noise. extra: prisms not in the world (other robots).
  DepthImage render(const RayCaster& scene, const Eigen::Isometry3d& world_T_optical, uint64_t seed,
                    const std::vector<Prism>& extra = {}) const;
  // The same without the level-camera fast path: every pixel cast as a 3D ray (the baseline).
  DepthImage renderPerRay(const RayCaster& scene, const Eigen::Isometry3d& world_T_optical, uint64_t seed,
                          const std::vector<Prism>& extra = {}) const;

 private:
  static bool isLevel(const Eigen::Isometry3d& world_T_optical);
  void renderLevel(const RayCaster& scene, const Eigen::Isometry3d& T, const std::vector<Prism>& extra,
                   DepthImage& img) const;
  void finish(DepthImage& img, uint64_t seed) const;  // range limits, noise, quantisation

  DepthCameraSettings s_;
  PinholeIntrinsics k_;
  std::vector<double> x_;  // (u - cx) / fx per column
  std::vector<double> y_;  // (v - cy) / fy per row
};

}  // namespace sim
}  // namespace fleet_mapping
