#pragma once
// Reads the x/y/z of a PCD file (any point type; ascii, binary or binary_compressed), organisation kept. Read by the
// package itself, not PCL (whose reader crashed on malformed files); callers see plain Eigen points.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace fleet_mapping {
namespace io {

struct XyzCloud {
  int width = 0;
  int height = 0;  // 1 for unorganised clouds
  std::vector<Eigen::Vector3f> points;  // row-major; NaN where the sensor saw nothing
};

// False (and why) when the file is missing, unreadable or has no x/y/z fields.
bool loadPcdXyz(const std::string& path, XyzCloud& out, std::string& why);

}  // namespace io
}  // namespace fleet_mapping
