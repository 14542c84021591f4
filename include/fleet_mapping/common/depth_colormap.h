#pragma once
// Turns a depth image into a picture a person can read (near = warm, far = cool, no return = black).
#include <opencv2/core.hpp>

#include "fleet_mapping/common/depth_image.h"

namespace fleet_mapping {

// BGR image; depths outside [min_depth, max_depth] metres are clamped.
cv::Mat colorizeDepth(const DepthImage& image, float min_depth, float max_depth);

// Writes an image to path via a temporary file and rename, so readers never see half a file.
bool writeImageAtomically(const std::string& path, const cv::Mat& image);

}  // namespace fleet_mapping
