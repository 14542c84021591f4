#include "fleet_mapping/planning/path_follower.h"

#include <algorithm>
#include <cmath>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace planning {

void FollowerSettings::validate() const {
  require(lookahead > 0.0, "lookahead", "must be > 0 m");
  require(max_linear > 0.0 && max_angular > 0.0, "max_linear/max_angular", "must be > 0");
  require(heading_gain > 0.0, "heading_gain", "must be > 0");
  require(turn_in_place_angle > 0.0 && turn_in_place_angle < M_PI, "turn_in_place_angle", "must be in (0, pi)");
  require(goal_tolerance > 0.0, "goal_tolerance", "must be > 0 m");
  require(slow_radius >= 0.0, "slow_radius", "must be >= 0 m");
  require(track_width > 0.0 && max_track_speed > 0.0, "track_width/max_track_speed", "must be > 0");
}

PathFollower::PathFollower(const FollowerSettings& s) : s_(s) { s_.validate(); }

void PathFollower::setPath(const std::vector<Eigen::Vector2d>& path) {
  // Densify to 5 cm so "closest" and "ahead" mean something on long straight segments.
  path_.clear();
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const int n = std::max(1, static_cast<int>(std::ceil((path[i + 1] - path[i]).norm() / 0.05)));
    for (int k = 0; k < n; ++k) path_.push_back(path[i] + (path[i + 1] - path[i]) * (static_cast<double>(k) / n));
  }
  if (!path.empty()) path_.push_back(path.back());
  closest_ = 0;
}

FollowCommand PathFollower::step(const Pose2D& robot) {
  FollowCommand c;
  if (path_.empty()) return c.done = true, c.status = "no path", c;
  const Eigen::Vector2d at(robot.x, robot.y);
  const double to_goal = (path_.back() - at).norm();
  if (to_goal <= s_.goal_tolerance) return c.done = true, c.status = "at the goal", c;
  // Closest point, searched forward from the last one (the robot does not go back along its path).
  const size_t window = std::min(path_.size(), closest_ + 40);
  for (size_t i = closest_; i < window; ++i)
    if ((path_[i] - at).norm() < (path_[closest_] - at).norm()) closest_ = i;
  size_t target = closest_;
  double along = 0.0;
  while (target + 1 < path_.size() && along < s_.lookahead) along += (path_[target + 1] - path_[target]).norm(), ++target;
  const Eigen::Vector2d d = path_[target] - at;
  const double err = wrapAngle(std::atan2(d.y(), d.x()) - robot.yaw);
  c.angular = std::max(-s_.max_angular, std::min(s_.max_angular, s_.heading_gain * err));
  const double slow = s_.slow_radius > 0.0 ? std::min(1.0, to_goal / s_.slow_radius) : 1.0;
  c.linear = std::abs(err) > s_.turn_in_place_angle ? 0.0 : s_.max_linear * std::cos(err) * std::max(0.2, slow);
  c.left = c.linear - 0.5 * s_.track_width * c.angular;
  c.right = c.linear + 0.5 * s_.track_width * c.angular;
  const double peak = std::max(std::abs(c.left), std::abs(c.right));
  if (peak > s_.max_track_speed) {  // scale both tracks (and the twist) together: same curvature
    const double k = s_.max_track_speed / peak;
    c.left *= k, c.right *= k, c.linear *= k, c.angular *= k;
  }
  c.status = c.linear == 0.0 ? "turning towards the path" : "following";
  return c;
}

}  // namespace planning
}  // namespace fleet_mapping
