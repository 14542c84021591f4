#include "fleet_mapping/common/depth_image.h"

#include <cmath>
#include <limits>

namespace fleet_mapping {

DepthImage::DepthImage(int w, int h)
    : width(w), height(h), depth(static_cast<size_t>(w) * h, std::numeric_limits<float>::quiet_NaN()) {}

size_t DepthImage::validCount() const {
  size_t n = 0;
  for (float d : depth) n += std::isfinite(d) ? 1 : 0;
  return n;
}

}  // namespace fleet_mapping
