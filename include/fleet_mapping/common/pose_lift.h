#pragma once
// A planar pose as a 3D transform on the floor (z = 0, rotation about z), and applied to a planar point.
#include <Eigen/Geometry>

#include "fleet_mapping/common/pose2d.h"

namespace fleet_mapping {

inline Eigen::Isometry3d liftPose(const Pose2D& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.x, p.y, 0.0);
  t.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

// T * p: the point p, given in T's frame, in T's parent frame.
inline Eigen::Vector2d transformPoint(const Pose2D& T, const Eigen::Vector2d& p) {
  const double c = std::cos(T.yaw), s = std::sin(T.yaw);
  return {T.x + c * p.x() - s * p.y(), T.y + s * p.x() + c * p.y()};
}

}  // namespace fleet_mapping
