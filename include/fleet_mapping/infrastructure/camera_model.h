#pragma once
// A fixed camera: pinhole intrinsics from width, height and horizontal field of view, placed in the world by its
// optical frame (REP 103: z forward, x right, y down), from a position and a target or a body roll-pitch-yaw.
// Pixels become rays in the world and world points pixels.
#include <Eigen/Geometry>

#include "fleet_mapping/common/pinhole.h"

namespace fleet_mapping {
namespace infrastructure {

struct Ray {
  Eigen::Vector3d origin, direction;  // world; direction of unit length
};

struct CameraModel {
  PinholeIntrinsics k;
  Eigen::Isometry3d world_T_optical = Eigen::Isometry3d::Identity();

  // Square pixels, the principal point at the image centre.
  static PinholeIntrinsics intrinsics(int width, int height, double hfov_rad);
  // The optical frame at position looking at target (image up as close to world up as it can be).
  static Eigen::Isometry3d lookAt(const Eigen::Vector3d& position, const Eigen::Vector3d& target);
  // The optical frame of a camera body (x forward, y left, z up) at position with roll, pitch, yaw.
  static Eigen::Isometry3d fromBodyRpy(const Eigen::Vector3d& position, const Eigen::Vector3d& rpy);

  Ray ray(const Eigen::Vector2d& pixel) const;
  // Pixel of a point in the optical frame (in front of the camera: z > 0).
  static Eigen::Vector2d pixelOf(const PinholeIntrinsics& k, const Eigen::Vector3d& optical) {
    return {k.fx * optical.x() / optical.z() + k.cx, k.fy * optical.y() / optical.z() + k.cy};
  }
  // Pixel of a world point; false when it is behind the camera (off-image pixels are returned as they are).
  bool project(const Eigen::Vector3d& world, Eigen::Vector2d& pixel) const;
  bool inImage(const Eigen::Vector2d& pixel, double border = 0.0) const;
};

}  // namespace infrastructure
}  // namespace fleet_mapping
