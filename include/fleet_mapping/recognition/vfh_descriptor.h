#pragma once
// The shape signature of one cluster: normals (PCL, radius search) and the Viewpoint Feature Histogram
// (308 bins, PCL's VFHEstimation, viewpoint the camera origin), normalised to sum 1.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "fleet_mapping/recognition/recogniser_settings.h"

namespace fleet_mapping {
namespace recognition {

constexpr int kVfhBins = 308;
using Signature = std::array<float, kVfhBins>;

struct Description {
  bool ok = false;
  Signature vfh{};
  std::string why;  // when not ok
  double normals_ms = 0, vfh_ms = 0;
};

// Points in the camera optical frame (the viewpoint is its origin).
Description describe(const std::vector<Eigen::Vector3f>& cluster, const DescriptorSettings& s);

// Chi-square distance of two normalised signatures: 0 identical, 2 disjoint.
double signatureDistance(const Signature& a, const Signature& b);

}  // namespace recognition
}  // namespace fleet_mapping
