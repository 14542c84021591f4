#pragma once
// The mission's path following, as the thesis did it: find the path point closest to the robot, aim a few
// points ahead (the path is finer than the footprint), steer by the heading error (turn in place when it
// is large), slow down near the goal, stop within the tolerance. Metres, radians, seconds, map frame.
// Beyond the thesis: on a new goal it first turns to face the path (the camera sees where it will drive),
// the aim point is pulled in at corners so the robot does not cut them, and a stalled robot backs off
// and tries again (easing forward instead when it cannot reverse either), giving up after max_recoveries stalls.
// A path may carry a final heading (a goal pose's yaw): at the goal the robot turns on the spot to it.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "fleet_mapping/common/pose2d.h"
#include "fleet_mapping/planning/stall_monitor.h"

namespace fleet_mapping {
namespace planning {

struct FollowerSettings {
  double lookahead = 0.35;          // m along the path from the closest point
  double corner_cut = 0.04;         // m: the line to the aim point stays this close to the path
  double max_linear = 0.3;          // m/s
  double max_angular = 1.0;         // rad/s
  double heading_gain = 2.0;        // rad/s per rad of heading error
  double turn_in_place_angle = 0.6; // rad: a larger heading error turns on the spot first
  double align_angle = 0.1;         // rad: on a new goal, turn on the spot until facing the path this well
  double goal_tolerance = 0.08;     // m
  double yaw_tolerance = 0.15;      // rad: at the goal, a final heading is reached this well
  double slow_radius = 0.5;         // m: speed falls linearly to the goal inside this
  double track_width = 0.4;         // m (the node reads the URDF)
  double max_track_speed = 0.5;     // m/s per track; both scale down together
  StallSettings stall;
  double backoff_distance = 0.25;   // m reversed after a stall
  double backoff_speed = 0.1;       // m/s
  int max_recoveries = 3;           // stalls per goal before giving up
  void validate() const;
};

struct FollowCommand {
  double linear = 0.0, angular = 0.0;  // m/s, rad/s
  double left = 0.0, right = 0.0;      // track speeds, m/s
  bool done = false;                   // at the goal, no path, or given up: stopped
  std::string status;
};

class PathFollower {
 public:
  explicit PathFollower(const FollowerSettings& s);
  // A new path; a new goal (not a replan towards the same one) also restarts alignment and recoveries.
  // After giving up, paths to the same goal are ignored until another goal comes.
  void setPath(const std::vector<Eigen::Vector2d>& path, std::optional<double> final_yaw = std::nullopt);
  FollowCommand step(const Pose2D& robot, double t);
  bool active() const { return !path_.empty(); }  // has a path to follow (not given up)
  size_t closestIndex() const { return closest_; }
  int recoveries() const { return recoveries_; }

 private:
  enum class Mode { Align, Follow, BackOff };
  size_t aimIndex(const Eigen::Vector2d& at);  // advances closest_
  FollowCommand command(double linear, double angular, const std::string& status) const;
  FollowCommand follow(const Pose2D& robot, double to_goal);
  FollowCommand atGoal(const Pose2D& robot) const;
  FollowCommand startBackOff(const Pose2D& robot, double t);

  FollowerSettings s_;
  std::vector<Eigen::Vector2d> path_;
  size_t closest_ = 0;
  Mode mode_ = Mode::Align;
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  std::optional<double> final_yaw_;
  bool has_goal_ = false, gave_up_ = false;
  StallMonitor stall_;
  int recoveries_ = 0;
  Pose2D backoff_from_;
  double backoff_start_ = 0.0;
  double backoff_sign_ = -1.0;  // -1 reversing; +1 when reversing was refused for a stall window
};

}  // namespace planning
}  // namespace fleet_mapping
