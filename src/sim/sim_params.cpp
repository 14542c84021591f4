#include "fleet_mapping/sim/sim_params.h"

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace sim {

DepthCameraSettings readCameraSettings(const ParamSource& p, const std::string& ns) {
  DepthCameraSettings c;
  p.read(ns + "width", c.width);
  p.read(ns + "height", c.height);
  p.read(ns + "hfov_deg", c.hfov_deg);
  p.read(ns + "min_depth", c.min_depth);
  p.read(ns + "max_depth", c.max_depth);
  p.read(ns + "rate_hz", c.rate_hz);
  p.read(ns + "noise", c.noise);
  p.read(ns + "noise_sigma_base", c.noise_sigma_base);
  p.read(ns + "noise_sigma_quadratic", c.noise_sigma_quadratic);
  p.read(ns + "quantise", c.quantise);
  p.read(ns + "baseline", c.baseline);
  p.read(ns + "disparity_subpixel", c.disparity_subpixel);
  c.validate();
  return c;
}

SimSettings readSimSettings(const ParamSource& p) {
  SimSettings s;
  p.read("physics_rate_hz", s.physics_rate_hz);
  p.read("command_timeout", s.command_timeout);
  p.read("seed", s.seed);
  p.read("robots_visible", s.robots_visible);
  s.camera = readCameraSettings(p);
  p.read("base/max_track_speed", s.base.max_track_speed);
  p.read("base/max_track_accel", s.base.max_track_accel);
  p.read("base/longitudinal_slip", s.base.longitudinal_slip);
  p.read("base/turn_slip", s.base.turn_slip);
  p.read("odometry_drift/scale_error_left", s.drift.scale_error_left);
  p.read("odometry_drift/scale_error_right", s.drift.scale_error_right);
  p.read("odometry_drift/yaw_bias_per_metre", s.drift.yaw_bias_per_metre);
  p.read("odometry_drift/noise_per_sqrt_metre", s.drift.noise_per_sqrt_metre);
  p.read("odometry_drift/turn_calibration_error", s.drift.turn_calibration_error);
  s.validate();
  return s;
}

Route readRoute(const ParamSource& p) {
  std::vector<double> flat;
  if (!p.get("route", flat)) throw SettingsError("route: missing (a list of [left, right, seconds] triples)");
  return Route::fromFlat(flat);
}

}  // namespace sim
}  // namespace fleet_mapping
