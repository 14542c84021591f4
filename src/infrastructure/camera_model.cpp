#include "fleet_mapping/infrastructure/camera_model.h"

#include <cmath>

namespace fleet_mapping {
namespace infrastructure {

PinholeIntrinsics CameraModel::intrinsics(int width, int height, double hfov_rad) {
  PinholeIntrinsics k;
  k.width = width, k.height = height;
  k.fx = k.fy = 0.5 * width / std::tan(0.5 * hfov_rad);
  k.cx = 0.5 * width, k.cy = 0.5 * height;
  return k;
}

Eigen::Isometry3d CameraModel::lookAt(const Eigen::Vector3d& position, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - position).normalized();
  // Image x to the right of the view: perpendicular to world up (any horizontal axis when looking straight down).
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);  // image down
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = x, t.linear().col(1) = y, t.linear().col(2) = z;
  t.translation() = position;
  return t;
}

Eigen::Isometry3d CameraModel::fromBodyRpy(const Eigen::Vector3d& position, const Eigen::Vector3d& rpy) {
  const Eigen::Matrix3d body = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix();
  Eigen::Matrix3d body_R_optical;  // optical z = body x, optical x = body -y, optical y = body -z
  body_R_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = body * body_R_optical;
  t.translation() = position;
  return t;
}

Ray CameraModel::ray(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector3d d((pixel.x() - k.cx) / k.fx, (pixel.y() - k.cy) / k.fy, 1.0);
  return {world_T_optical.translation(), (world_T_optical.linear() * d).normalized()};
}

bool CameraModel::project(const Eigen::Vector3d& world, Eigen::Vector2d& pixel) const {
  const Eigen::Vector3d p = world_T_optical.inverse() * world;
  if (p.z() <= 1e-6) return false;
  pixel = pixelOf(k, p);
  return true;
}

bool CameraModel::inImage(const Eigen::Vector2d& pixel, double border) const {
  return pixel.x() >= border && pixel.y() >= border && pixel.x() <= k.width - border && pixel.y() <= k.height - border;
}

}  // namespace infrastructure
}  // namespace fleet_mapping
