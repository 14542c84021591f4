#pragma once
// Objectron's 9 box keypoints: 0 the centre, 1..8 the corners. In Objectron's box frame (x, y up, z) corner k has
// the signs x: - for 1-4, + for 5-8; y: - for 1, 2, 5, 6 (bottom), + for 3, 4, 7, 8 (top); z: - for odd k, + for
// even k. Here that frame is the upright box's: Objectron's x is the box's length (along yaw), its y is up (z) and
// its z is the box's -y (so the frame stays right-handed). docs/infrastructure.md has the picture.
#include <Eigen/Core>
#include <array>

namespace fleet_mapping {
namespace infrastructure {

constexpr int kKeypoints = 9;

// A box standing upright: centre in the world (z up), size = length (along yaw), width, height; yaw about z.
struct UprightBox {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  double yaw = 0.0;
};

using BoxPoints = std::array<Eigen::Vector3d, kKeypoints>;

// Corner k's signs in the upright box's frame (x along yaw, y left, z up); k = 0 (the centre) is all zero.
Eigen::Vector3d cornerSigns(int k);
// The 9 keypoints in the world, in Objectron's order.
BoxPoints boxKeypoints(const UprightBox& b);
// The upright box nearest 9 points in Objectron's order: centre from them all, yaw from the length edges,
// each size from the mean of its four edges.
UprightBox boxFromKeypoints(const BoxPoints& p);

}  // namespace infrastructure
}  // namespace fleet_mapping
