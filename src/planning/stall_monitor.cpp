#include "fleet_mapping/planning/stall_monitor.h"

#include <cmath>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace planning {

void StallSettings::validate() const {
  require(window >= 0.0, "stall_window", "must be >= 0 s");
  require(min_travel > 0.0, "stall_min_travel", "must be > 0 m");
  require(min_turn > 0.0, "stall_min_turn", "must be > 0 rad");
}

void StallMonitor::add(double t, const Pose2D& pose, bool commanded) {
  if (!commanded || s_.window <= 0.0) return reset();
  if (!samples_.empty() && t < samples_.back().t) reset();  // time went back (a bag loop, sim reset)
  samples_.push_back({t, pose});
  while (samples_.size() > 2 && samples_[1].t <= t - s_.window) samples_.pop_front();
  const Sample& first = samples_.front();
  if (t - first.t < s_.window) return void(stalled_ = false);
  double travel = 0.0, turn = 0.0;  // the furthest the robot got from where the window starts
  for (const Sample& s : samples_) {
    travel = std::max(travel, std::hypot(s.pose.x - first.pose.x, s.pose.y - first.pose.y));
    turn = std::max(turn, std::abs(wrapAngle(s.pose.yaw - first.pose.yaw)));
  }
  stalled_ = travel < s_.min_travel && turn < s_.min_turn;
}

}  // namespace planning
}  // namespace fleet_mapping
