#pragma once
// Track-encoder odometry with configurable drift: integrates track distances with a calibrated effective
// track width (the simulator passes track width * turn slip, as a calibrated robot would); scale errors, a
// turn-calibration error, a heading bias per metre and random-walk noise add drift. Deterministic for a seed.
#include <cstdint>
#include <random>

#include "fleet_mapping/common/pose2d.h"

namespace fleet_mapping {
namespace sim {

struct OdometryDriftSettings {
  double scale_error_left = 0.0;   // measured = true * (1 + error)
  double scale_error_right = 0.0;
  double yaw_bias_per_metre = 0.0;  // rad added per metre travelled
  double noise_per_sqrt_metre = 0.0;  // std dev of each track's distance error, m per sqrt(m)
  double turn_calibration_error = 0.0;  // effective track width used = true one * (1 + error)
  void validate() const;
};

class WheelOdometry {
 public:
  WheelOdometry(double effective_track_width, const OdometryDriftSettings& drift, uint64_t seed);

  // Track distances travelled since the last update (m).
  void update(double d_left, double d_right);
  const Pose2D& pose() const { return pose_; }  // odom frame: starts at the origin
  double linearVelocity(double dt) const { return dt > 0 ? last_v_ / dt : 0.0; }

 private:
  double track_width_;
  OdometryDriftSettings drift_;
  std::mt19937_64 rng_;
  Pose2D pose_;
  double last_v_ = 0.0;
};

}  // namespace sim
}  // namespace fleet_mapping
