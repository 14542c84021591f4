#pragma once
// A read-only view of x/y/z float32 points in any packed buffer (a PointCloud2's data, a vector of
// Eigen::Vector3f), so big clouds reach the cores without a copy. Metres, the cloud's own frame.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace fleet_mapping {

struct PointView {
  const uint8_t* data = nullptr;
  size_t count = 0;
  size_t stride = 12;  // bytes from one point to the next
  size_t x_offset = 0, y_offset = 4, z_offset = 8;

  Eigen::Vector3f at(size_t i) const {
    const uint8_t* p = data + i * stride;
    float x, y, z;
    std::memcpy(&x, p + x_offset, 4);
    std::memcpy(&y, p + y_offset, 4);
    std::memcpy(&z, p + z_offset, 4);
    return {x, y, z};
  }

  static PointView of(const std::vector<Eigen::Vector3f>& points) {
    PointView v;
    v.data = reinterpret_cast<const uint8_t*>(points.data());
    v.count = points.size();
    v.stride = sizeof(Eigen::Vector3f);
    return v;
  }
};

}  // namespace fleet_mapping
