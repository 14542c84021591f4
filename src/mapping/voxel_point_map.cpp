#include "fleet_mapping/mapping/voxel_point_map.h"

#include <cmath>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace mapping {
namespace {
constexpr int kBits = 21;  // per axis: +-1e6 voxels
constexpr int kOffset = 1 << (kBits - 1);
constexpr uint64_t kMask = (1ULL << kBits) - 1;
}  // namespace

VoxelPointMap::VoxelPointMap(double voxel, int stride, double max_range)
    : voxel_(voxel), max_range_(max_range), stride_(stride) {
  require(voxel > 0.001, "point_map_voxel", "must be > 0.001 m");
  require(stride >= 1, "point_map_stride", "must be >= 1");
  require(max_range > 0.0, "max_range", "must be > 0 m");
}

uint64_t VoxelPointMap::key(int x, int y, int z) {
  return ((static_cast<uint64_t>(x + kOffset) & kMask) << (2 * kBits)) |
         ((static_cast<uint64_t>(y + kOffset) & kMask) << kBits) | (static_cast<uint64_t>(z + kOffset) & kMask);
}

size_t VoxelPointMap::insert(const PointView& cloud, const Eigen::Isometry3d& T) {
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  const float r2max = static_cast<float>(max_range_ * max_range_), inv = static_cast<float>(1.0 / voxel_);
  const size_t before = voxels_.size();
  for (size_t i = 0; i < cloud.count; i += stride_) {
    const Eigen::Vector3f p = cloud.at(i);
    if (!p.allFinite() || p.squaredNorm() > r2max) continue;
    const Eigen::Vector3f w = R * p + t;
    voxels_.insert(key(static_cast<int>(std::floor(w.x() * inv)), static_cast<int>(std::floor(w.y() * inv)),
                       static_cast<int>(std::floor(w.z() * inv))));
  }
  return voxels_.size() - before;
}

std::vector<Eigen::Vector3f> VoxelPointMap::centres() const {
  std::vector<Eigen::Vector3f> out;
  out.reserve(voxels_.size());
  const float v = static_cast<float>(voxel_);
  for (uint64_t k : voxels_) {
    const int x = static_cast<int>((k >> (2 * kBits)) & kMask) - kOffset;
    const int y = static_cast<int>((k >> kBits) & kMask) - kOffset;
    const int z = static_cast<int>(k & kMask) - kOffset;
    out.emplace_back((x + 0.5f) * v, (y + 0.5f) * v, (z + 0.5f) * v);
  }
  return out;
}

}  // namespace mapping
}  // namespace fleet_mapping
