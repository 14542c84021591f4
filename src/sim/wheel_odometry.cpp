#include "fleet_mapping/sim/wheel_odometry.h"

#include <cmath>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/sim/tracked_base.h"

namespace fleet_mapping {
namespace sim {

void OdometryDriftSettings::validate() const {
  require(std::abs(scale_error_left) < 0.5, "scale_error_left", "must be in (-0.5, 0.5)");
  require(std::abs(scale_error_right) < 0.5, "scale_error_right", "must be in (-0.5, 0.5)");
  require(std::isfinite(yaw_bias_per_metre), "yaw_bias_per_metre", "must be finite");
  require(noise_per_sqrt_metre >= 0.0, "noise_per_sqrt_metre", "must be >= 0");
  require(std::abs(turn_calibration_error) < 0.5, "turn_calibration_error", "must be in (-0.5, 0.5)");
}

WheelOdometry::WheelOdometry(double effective_track_width, const OdometryDriftSettings& drift, uint64_t seed)
    : track_width_(effective_track_width * (1.0 + drift.turn_calibration_error)), drift_(drift), rng_(seed) {
  drift_.validate();
}

void WheelOdometry::update(double d_left, double d_right) {
  double l = d_left * (1.0 + drift_.scale_error_left), r = d_right * (1.0 + drift_.scale_error_right);
  if (drift_.noise_per_sqrt_metre > 0.0) {
    std::normal_distribution<double> g(0.0, 1.0);
    l += drift_.noise_per_sqrt_metre * std::sqrt(std::abs(d_left)) * g(rng_);
    r += drift_.noise_per_sqrt_metre * std::sqrt(std::abs(d_right)) * g(rng_);
  }
  const double ds = 0.5 * (l + r);
  const double dth = (r - l) / track_width_ + drift_.yaw_bias_per_metre * 0.5 * (std::abs(l) + std::abs(r));
  pose_ = integrateTwist(pose_, ds, dth, 1.0);
  last_v_ = ds;
}

}  // namespace sim
}  // namespace fleet_mapping
