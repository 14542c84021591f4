#pragma once
// Skid-steer (tracked) base kinematics with track slip. Track speeds in m/s, pose in the world frame.
#include "fleet_mapping/common/pose2d.h"

namespace fleet_mapping {
namespace sim {

struct TrackedBaseSettings {
  double track_width = 0.4;     // m, from the URDF
  double max_track_speed = 1.0; // m/s, commands are clamped to this
  double max_track_accel = 2.0; // m/s^2 per track
  double longitudinal_slip = 0.03;  // fraction of track speed lost to the ground
  double turn_slip = 1.25;          // ICR expansion: yaw rate = (vr - vl) / (track_width * turn_slip)
  void validate() const;
};

class TrackedBase {
 public:
  explicit TrackedBase(const TrackedBaseSettings& s, const Pose2D& start = {});

  // Advances dt seconds towards the commanded track speeds; returns nothing, updates pose and track speeds.
  void step(double dt, double cmd_left, double cmd_right);
  void stop() { left_ = right_ = 0.0; }
  void setPose(const Pose2D& p) { pose_ = p; }

  const Pose2D& pose() const { return pose_; }
  double leftSpeed() const { return left_; }   // actual track (encoder) speeds, m/s
  double rightSpeed() const { return right_; }
  double linearVelocity() const;   // body frame, m/s
  double angularVelocity() const;  // rad/s

 private:
  TrackedBaseSettings s_;
  Pose2D pose_;
  double left_ = 0.0, right_ = 0.0;
};

// Exact integration of a constant (v, w) twist over dt.
Pose2D integrateTwist(const Pose2D& p, double v, double w, double dt);

}  // namespace sim
}  // namespace fleet_mapping
