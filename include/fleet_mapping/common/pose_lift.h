#pragma once
// A planar pose as a 3D transform on the floor (z = 0, rotation about z).
#include <Eigen/Geometry>

#include "fleet_mapping/common/pose2d.h"

namespace fleet_mapping {

inline Eigen::Isometry3d liftPose(const Pose2D& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.x, p.y, 0.0);
  t.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

}  // namespace fleet_mapping
