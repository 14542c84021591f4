#include "fleet_mapping/planning/path_follower.h"

#include <algorithm>
#include <cmath>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/robot/track_command.h"

namespace fleet_mapping {
namespace planning {
namespace {

// Distance from p to the segment a-b.
double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = ab.squaredNorm() > 0.0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

void FollowerSettings::validate() const {
  require(lookahead > 0.0, "lookahead", "must be > 0 m");
  require(corner_cut > 0.0, "corner_cut", "must be > 0 m");
  require(max_linear > 0.0 && max_angular > 0.0, "max_linear/max_angular", "must be > 0");
  require(heading_gain > 0.0, "heading_gain", "must be > 0");
  require(turn_in_place_angle > 0.0 && turn_in_place_angle < M_PI, "turn_in_place_angle", "must be in (0, pi)");
  require(align_angle > 0.0 && align_angle <= turn_in_place_angle, "align_angle", "must be in (0, turn_in_place_angle]");
  require(goal_tolerance > 0.0, "goal_tolerance", "must be > 0 m");
  require(yaw_tolerance > 0.0, "yaw_tolerance", "must be > 0 rad");
  require(slow_radius >= 0.0, "slow_radius", "must be >= 0 m");
  require(track_width > 0.0 && max_track_speed > 0.0, "track_width/max_track_speed", "must be > 0");
  stall.validate();
  require(backoff_distance >= 0.0 && backoff_speed > 0.0, "backoff_distance/backoff_speed", "must be >= 0 m, > 0 m/s");
  require(max_recoveries >= 0, "max_recoveries", "must be >= 0");
}

PathFollower::PathFollower(const FollowerSettings& s) : s_(s), stall_(s.stall) { s_.validate(); }

void PathFollower::setPath(const std::vector<Eigen::Vector2d>& path, std::optional<double> final_yaw) {
  const bool new_goal = !has_goal_ || path.empty() || (path.back() - goal_).norm() > s_.goal_tolerance;
  if (!new_goal && gave_up_) return;  // replans towards a goal it gave up on do not restart it
  if (new_goal) mode_ = Mode::Align, recoveries_ = 0, gave_up_ = false, stall_.reset();
  has_goal_ = !path.empty();
  if (has_goal_) goal_ = path.back();
  final_yaw_ = final_yaw;
  // Densify to 5 cm so "closest" and "ahead" mean something on long straight segments.
  path_.clear();
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const int n = std::max(1, static_cast<int>(std::ceil((path[i + 1] - path[i]).norm() / 0.05)));
    for (int k = 0; k < n; ++k) path_.push_back(path[i] + (path[i + 1] - path[i]) * (static_cast<double>(k) / n));
  }
  if (!path.empty()) path_.push_back(path.back());
  closest_ = 0;
}

size_t PathFollower::aimIndex(const Eigen::Vector2d& at) {
  // Closest point, searched forward from the last one (the robot does not go back along its path).
  const size_t window = std::min(path_.size(), closest_ + 40);
  for (size_t i = closest_; i < window; ++i)
    if ((path_[i] - at).norm() < (path_[closest_] - at).norm()) closest_ = i;
  // Ahead by the look-ahead, but no further than the straight line to it stays on the path (corners).
  size_t target = closest_;
  double along = 0.0;
  while (target + 1 < path_.size() && along < s_.lookahead) {
    bool hugs = true;
    for (size_t k = closest_ + 1; k <= target && hugs; ++k) hugs = segmentDistance(path_[k], at, path_[target + 1]) <= s_.corner_cut;
    if (!hugs && target > closest_) break;
    along += (path_[target + 1] - path_[target]).norm(), ++target;
  }
  return target;
}

FollowCommand PathFollower::command(double linear, double angular, const std::string& status) const {
  const robot::TrackSpeeds t = robot::trackSpeeds(linear, angular, s_.track_width, s_.max_track_speed);
  FollowCommand c;
  c.linear = t.linear, c.angular = t.angular, c.left = t.left, c.right = t.right, c.status = status;
  return c;
}

FollowCommand PathFollower::follow(const Pose2D& robot, double to_goal) {
  const Eigen::Vector2d d = path_[aimIndex({robot.x, robot.y})] - Eigen::Vector2d(robot.x, robot.y);
  const double err = wrapAngle(std::atan2(d.y(), d.x()) - robot.yaw);
  const double angular = std::clamp(s_.heading_gain * err, -s_.max_angular, s_.max_angular);
  if (mode_ == Mode::Align && std::abs(err) >= s_.align_angle) return command(0.0, angular, "turning to face the path");
  mode_ = Mode::Follow;
  if (std::abs(err) > s_.turn_in_place_angle) return command(0.0, angular, "turning towards the path");
  const double slow = s_.slow_radius > 0.0 ? std::min(1.0, to_goal / s_.slow_radius) : 1.0;
  return command(s_.max_linear * std::cos(err) * std::max(0.2, slow), angular, "following");
}

// At the goal: done, or first turning on the spot to the final heading.
FollowCommand PathFollower::atGoal(const Pose2D& robot) const {
  const double err = final_yaw_ ? wrapAngle(*final_yaw_ - robot.yaw) : 0.0;
  if (std::abs(err) > s_.yaw_tolerance)
    return command(0.0, std::clamp(s_.heading_gain * err, -s_.max_angular, s_.max_angular), "turning to the goal heading");
  FollowCommand c;
  return c.done = true, c.status = "at the goal", c;
}

FollowCommand PathFollower::startBackOff(const Pose2D& robot, double t) {
  stall_.reset();
  if (++recoveries_ > s_.max_recoveries) {
    path_.clear(), gave_up_ = true;
    FollowCommand c = command(0.0, 0.0, "stuck: stalled " + std::to_string(recoveries_) + " times, gave up");
    return c.done = true, c;
  }
  mode_ = Mode::BackOff, backoff_from_ = robot, backoff_start_ = t, backoff_sign_ = -1.0;
  return command(-s_.backoff_speed, 0.0, "stalled: backing off");
}

FollowCommand PathFollower::step(const Pose2D& robot, double t) {
  FollowCommand c;
  if (path_.empty()) return c.done = true, c.status = "no path", c;
  const double to_goal = (path_.back() - Eigen::Vector2d(robot.x, robot.y)).norm();
  if (to_goal <= s_.goal_tolerance) return atGoal(robot);
  if (mode_ == Mode::BackOff) {
    const double moved = std::hypot(robot.x - backoff_from_.x, robot.y - backoff_from_.y);
    // Reversing refused too (pinned from behind, e.g. a bin in the camera's blind range): ease forward instead.
    if (backoff_sign_ < 0.0 && moved < s_.stall.min_travel && t - backoff_start_ > s_.stall.window)
      backoff_sign_ = 1.0, backoff_from_ = robot, backoff_start_ = t;
    const bool far = moved >= s_.backoff_distance;
    const bool late = t - backoff_start_ > 2.0 * s_.backoff_distance / s_.backoff_speed + 1.0;
    if (!far && !late)
      return command(backoff_sign_ * s_.backoff_speed, 0.0,
                     backoff_sign_ < 0.0 ? "stalled: backing off" : "stalled: cannot reverse, easing forward");
    mode_ = Mode::Align;  // look again before driving on: the planner has had time to see the obstacle
  }
  c = follow(robot, to_goal);
  stall_.add(t, robot, c.linear != 0.0 || c.angular != 0.0);
  return stall_.stalled() ? startBackOff(robot, t) : c;
}

}  // namespace planning
}  // namespace fleet_mapping
