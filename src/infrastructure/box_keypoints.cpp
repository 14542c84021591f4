#include "fleet_mapping/infrastructure/box_keypoints.h"

#include <cmath>

namespace fleet_mapping {
namespace infrastructure {

Eigen::Vector3d cornerSigns(int k) {
  if (k <= 0 || k >= kKeypoints) return Eigen::Vector3d::Zero();
  const double ox = k <= 4 ? -1.0 : 1.0;                                // Objectron's x
  const double oy = (k == 1 || k == 2 || k == 5 || k == 6) ? -1.0 : 1.0;  // Objectron's y: up
  const double oz = k % 2 == 1 ? -1.0 : 1.0;                            // Objectron's z: the box's -y
  return {ox, -oz, oy};
}

BoxPoints boxKeypoints(const UprightBox& b) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  BoxPoints out;
  for (int k = 0; k < kKeypoints; ++k) {
    const Eigen::Vector3d l = cornerSigns(k).cwiseProduct(b.size) * 0.5;
    out[k] = b.centre + Eigen::Vector3d(c * l.x() - s * l.y(), s * l.x() + c * l.y(), l.z());
  }
  return out;
}

UprightBox boxFromKeypoints(const BoxPoints& p) {
  UprightBox b;
  b.centre = p[0];
  for (int k = 1; k < kKeypoints; ++k) b.centre += p[k];
  b.centre /= kKeypoints;
  // Edges between corners that differ in one sign only: 4 along each axis of the box.
  Eigen::Vector3d along_x = Eigen::Vector3d::Zero(), len = Eigen::Vector3d::Zero();
  for (int a = 1; a < kKeypoints; ++a)
    for (int b2 = a + 1; b2 < kKeypoints; ++b2) {
      const Eigen::Vector3d d = cornerSigns(b2) - cornerSigns(a);
      for (int axis = 0; axis < 3; ++axis) {
        if (std::abs(d[axis]) < 1.0 || (d - Eigen::Vector3d::Unit(axis) * d[axis]).norm() > 0.0) continue;
        const Eigen::Vector3d e = (p[b2] - p[a]) * (d[axis] > 0 ? 1.0 : -1.0);
        len[axis] += e.norm() / 4.0;
        if (axis == 0) along_x += e;
      }
    }
  b.size = len;
  b.yaw = std::atan2(along_x.y(), along_x.x());
  return b;
}

}  // namespace infrastructure
}  // namespace fleet_mapping
