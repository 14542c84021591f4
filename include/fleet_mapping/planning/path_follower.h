#pragma once
// The mission's path following, as the thesis did it: find the path point closest to the robot, aim a few
// points ahead (the path is finer than the footprint), steer by the heading error (turn in place when it
// is large), slow down near the goal, stop within the tolerance. Metres, radians, map frame.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "fleet_mapping/common/pose2d.h"

namespace fleet_mapping {
namespace planning {

struct FollowerSettings {
  double lookahead = 0.35;          // m along the path from the closest point
  double max_linear = 0.3;          // m/s
  double max_angular = 1.0;         // rad/s
  double heading_gain = 2.0;        // rad/s per rad of heading error
  double turn_in_place_angle = 0.6; // rad: a larger heading error turns on the spot first
  double goal_tolerance = 0.08;     // m
  double slow_radius = 0.5;         // m: speed falls linearly to the goal inside this
  double track_width = 0.4;         // m (the node reads the URDF)
  double max_track_speed = 0.5;     // m/s per track; both scale down together
  void validate() const;
};

struct FollowCommand {
  double linear = 0.0, angular = 0.0;  // m/s, rad/s
  double left = 0.0, right = 0.0;      // track speeds, m/s
  bool done = false;                   // at the goal (or no path): stopped
  std::string status;
};

class PathFollower {
 public:
  explicit PathFollower(const FollowerSettings& s);
  void setPath(const std::vector<Eigen::Vector2d>& path);  // resets progress
  FollowCommand step(const Pose2D& robot);
  size_t closestIndex() const { return closest_; }

 private:
  FollowerSettings s_;
  std::vector<Eigen::Vector2d> path_;
  size_t closest_ = 0;
};

}  // namespace planning
}  // namespace fleet_mapping
