#include "fleet_mapping/sim/tracked_base.h"

#include <algorithm>
#include <cmath>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace sim {

void TrackedBaseSettings::validate() const {
  require(track_width > 0.0, "track_width", "must be > 0 m");
  require(max_track_speed > 0.0, "max_track_speed", "must be > 0 m/s");
  require(max_track_accel > 0.0, "max_track_accel", "must be > 0 m/s^2");
  require(longitudinal_slip >= 0.0 && longitudinal_slip < 1.0, "longitudinal_slip", "must be in [0, 1)");
  require(turn_slip >= 1.0, "turn_slip", "must be >= 1 (1 = no skid)");
}

TrackedBase::TrackedBase(const TrackedBaseSettings& s, const Pose2D& start) : s_(s), pose_(start) { s_.validate(); }

namespace {
double approach(double current, double target, double max_step) {
  return current + std::max(-max_step, std::min(max_step, target - current));
}
}  // namespace

void TrackedBase::step(double dt, double cmd_left, double cmd_right) {
  const double cap = s_.max_track_speed;
  left_ = approach(left_, std::max(-cap, std::min(cap, cmd_left)), s_.max_track_accel * dt);
  right_ = approach(right_, std::max(-cap, std::min(cap, cmd_right)), s_.max_track_accel * dt);
  pose_ = integrateTwist(pose_, linearVelocity(), angularVelocity(), dt);
}

double TrackedBase::linearVelocity() const { return 0.5 * (left_ + right_) * (1.0 - s_.longitudinal_slip); }

double TrackedBase::angularVelocity() const {
  return (right_ - left_) * (1.0 - s_.longitudinal_slip) / (s_.track_width * s_.turn_slip);
}

Pose2D integrateTwist(const Pose2D& p, double v, double w, double dt) {
  const double th = w * dt;
  if (std::abs(th) < 1e-9) {
    return {p.x + v * dt * std::cos(p.yaw + 0.5 * th), p.y + v * dt * std::sin(p.yaw + 0.5 * th), wrapAngle(p.yaw + th)};
  }
  const double r = v / w;
  return {p.x + r * (std::sin(p.yaw + th) - std::sin(p.yaw)), p.y - r * (std::cos(p.yaw + th) - std::cos(p.yaw)),
          wrapAngle(p.yaw + th)};
}

}  // namespace sim
}  // namespace fleet_mapping
