#pragma once
// The optional 3D point map (the thesis' corridor figure): every point seen, kept once per voxel.
// Map frame, metres; memory grows with the number of occupied voxels.
#include <Eigen/Geometry>
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "fleet_mapping/common/point_view.h"

namespace fleet_mapping {
namespace mapping {

class VoxelPointMap {
 public:
  // voxel: edge length (m); stride: use every n-th point of a cloud; max_range: farther points are dropped.
  VoxelPointMap(double voxel, int stride, double max_range);

  // Returns how many new voxels the cloud filled.
  size_t insert(const PointView& cloud, const Eigen::Isometry3d& map_T_sensor);
  std::vector<Eigen::Vector3f> centres() const;
  size_t size() const { return voxels_.size(); }

 private:
  static uint64_t key(int x, int y, int z);
  double voxel_, max_range_;
  int stride_;
  std::unordered_set<uint64_t> voxels_;
};

}  // namespace mapping
}  // namespace fleet_mapping
