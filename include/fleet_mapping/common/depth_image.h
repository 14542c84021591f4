#pragma once
// An organised depth image: metres along the optical axis, NaN where the sensor saw nothing.
#include <cstddef>
#include <vector>

namespace fleet_mapping {

struct DepthImage {
  int width = 0;
  int height = 0;
  std::vector<float> depth;  // row-major, width * height

  DepthImage() = default;
  DepthImage(int w, int h);
  float& at(int u, int v) { return depth[static_cast<size_t>(v) * width + u]; }
  float at(int u, int v) const { return depth[static_cast<size_t>(v) * width + u]; }
  size_t validCount() const;
};

}  // namespace fleet_mapping
