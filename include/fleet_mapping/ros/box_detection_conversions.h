#pragma once
// fleet_mapping/BoxDetection <-> the infrastructure core's 9 pixel keypoints (Objectron's order).
#include <array>
#include <string>

#include "fleet_mapping/BoxDetection.h"
#include "fleet_mapping/infrastructure/box_keypoints.h"

namespace fleet_mapping {
namespace ros_conv {

using BoxPixels = std::array<Eigen::Vector2d, infrastructure::kKeypoints>;

// The 9 pixel keypoints of a detection; false (why) when there are not 9 of each or one is not finite.
bool keypointsOf(const fleet_mapping::BoxDetection& d, BoxPixels& pixels, std::string& why);
// A detection of 9 pixel keypoints in an image of width x height (normalised ones filled in; no 3D keypoints).
fleet_mapping::BoxDetection toBoxDetectionMsg(const std::string& label, double score, const BoxPixels& pixels, int width,
                                              int height);

}  // namespace ros_conv
}  // namespace fleet_mapping
