#pragma once
// A planar pose as a 3D transform on the floor (z = 0, rotation about z), and applied to a planar point.
#include <Eigen/Geometry>
#include <cmath>

#include "fleet_mapping/common/pose2d.h"

namespace fleet_mapping {

inline Eigen::Isometry3d liftPose(const Pose2D& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.x, p.y, 0.0);
  t.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

// A 3D transform's planar part: its translation's x, y and the heading of its x axis.
inline Pose2D flattenPose(const Eigen::Isometry3d& t) {
  const Eigen::Vector3d x_axis = t.linear().col(0);
  return {t.translation().x(), t.translation().y(), std::atan2(x_axis.y(), x_axis.x())};
}

// T * p: the point p, given in T's frame, in T's parent frame.
inline Eigen::Vector2d transformPoint(const Pose2D& T, const Eigen::Vector2d& p) {
  const double c = std::cos(T.yaw), s = std::sin(T.yaw);
  return {T.x + c * p.x() - s * p.y(), T.y + s * p.x() + c * p.y()};
}

}  // namespace fleet_mapping
