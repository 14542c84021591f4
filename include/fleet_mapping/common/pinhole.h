#pragma once
// A pinhole camera (square or not): pixel <-> optical-frame point, REP 103 optical axes, metres and pixels.
#include <Eigen/Core>
#include <vector>

#include "fleet_mapping/common/depth_image.h"

namespace fleet_mapping {

struct PinholeIntrinsics {
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;

  // Pixel (u, v) and depth of a point in the optical frame; false when behind the camera or off-image.
  bool project(const Eigen::Vector3d& p, Eigen::Vector2d& uv, double& depth) const;
  Eigen::Vector3d backProject(double u, double v, double depth) const;
};

// Every pixel of a depth image as an optical-frame point (row-major, NaN where there is no depth).
std::vector<Eigen::Vector3f> depthToPoints(const DepthImage& depth, const PinholeIntrinsics& k);

}  // namespace fleet_mapping
