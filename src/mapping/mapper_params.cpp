#include "fleet_mapping/mapping/mapper_params.h"

#include "fleet_mapping/mapping/depth_odometry.h"

namespace fleet_mapping {
namespace mapping {

MapperSettings readMapperSettings(const ParamSource& p, MapperSettings s) {
  p.read("resolution", s.resolution);
  p.read("floor_clearance", s.floor_clearance);
  p.read("robot_height", s.robot_height);
  p.read("min_range", s.min_range);
  p.read("max_range", s.max_range);
  p.readDegrees("bearing_step_deg", s.bearing_step);
  p.read("log_odds_hit", s.log_odds_hit);
  p.read("log_odds_miss", s.log_odds_miss);
  p.read("log_odds_min", s.log_odds_min);
  p.read("log_odds_max", s.log_odds_max);
  p.read("occupied_threshold", s.occupied_threshold);
  p.read("free_threshold", s.free_threshold);
  p.read("clear_along_floor", s.clear_along_floor);
  p.read("range_noise_base", s.range_noise_base);
  p.read("range_noise_quadratic", s.range_noise_quadratic);
  p.read("recentre_sigmas", s.recentre_sigmas);
  s.validate();
  return s;
}

MatcherSettings readMatcherSettings(const ParamSource& p, const std::string& ns, MatcherSettings m) {
  p.read(ns + "enabled", m.enabled);
  p.read(ns + "linear_window", m.linear_window);
  p.readDegrees(ns + "angular_window_deg", m.angular_window);
  p.readDegrees(ns + "angular_step_deg", m.angular_step);
  p.read(ns + "sigma", m.sigma);
  p.read(ns + "min_score", m.min_score);
  p.read(ns + "min_points", m.min_points);
  p.read(ns + "max_points", m.max_points);
  p.read(ns + "prior_weight", m.prior_weight);
  p.read(ns + "ambiguity", m.ambiguity);
  p.read(ns + "min_map_cells", m.min_map_cells);
  p.read(ns + "max_range", m.max_range);
  p.read(ns + "search_block", m.search_block);
  p.read(ns + "score_over_all_points", m.score_over_all_points);
  m.validate();
  return m;
}

DepthOdometrySettings readDepthOdometrySettings(const ParamSource& p, DepthOdometrySettings s) {
  s.map = readMapperSettings(p, s.map);
  s.matcher = readMatcherSettings(p, "matcher/", s.matcher);
  p.read("motion/turn_slip", s.motion.turn_slip);
  p.read("motion/longitudinal_slip", s.motion.longitudinal_slip);
  p.read("motion/max_track_accel", s.motion.max_track_accel);
  p.read("local_map_radius", s.local_map_radius);
  p.read("reseed_scans", s.reseed_scans);
  p.read("lost_after", s.lost_after);
  p.read("recovery_linear_window", s.recovery_linear_window);
  p.readDegrees("recovery_angular_window_deg", s.recovery_angular_window);
  p.read("recovery_min_score", s.recovery_min_score);
  p.read("recovery_frames", s.recovery_frames);
  p.read("max_frame_gap", s.max_frame_gap);
  p.read("matched_sigma_xy", s.matched_sigma_xy);
  p.read("matched_sigma_yaw", s.matched_sigma_yaw);
  p.read("coast_sigma_fraction", s.coast_sigma_fraction);
  p.read("degenerate_below", s.degenerate_below);
  p.read("blind_holds_position", s.blind_holds_position);
  p.read("blind_turn_time", s.blind_turn_time);
  s.validate();
  return s;
}

}  // namespace mapping
}  // namespace fleet_mapping
