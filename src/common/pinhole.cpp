#include "fleet_mapping/common/pinhole.h"

#include <cmath>
#include <limits>

namespace fleet_mapping {

bool PinholeIntrinsics::project(const Eigen::Vector3d& p, Eigen::Vector2d& uv, double& depth) const {
  if (p.z() <= 0.0) return false;
  uv = Eigen::Vector2d(fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy);
  depth = p.z();
  return uv.x() > -0.5 && uv.y() > -0.5 && uv.x() < width - 0.5 && uv.y() < height - 0.5;
}

Eigen::Vector3d PinholeIntrinsics::backProject(double u, double v, double depth) const {
  return Eigen::Vector3d((u - cx) / fx * depth, (v - cy) / fy * depth, depth);
}

std::vector<Eigen::Vector3f> depthToPoints(const DepthImage& depth, const PinholeIntrinsics& k) {
  std::vector<Eigen::Vector3f> pts(depth.depth.size());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const float z = depth.at(u, v);
      pts[static_cast<size_t>(v) * depth.width + u] =
          std::isfinite(z) && z > 0.0f ? Eigen::Vector3f(static_cast<float>((u - k.cx) / k.fx) * z,
                                                         static_cast<float>((v - k.cy) / k.fy) * z, z)
                                       : Eigen::Vector3f(nan, nan, nan);
    }
  }
  return pts;
}

}  // namespace fleet_mapping
