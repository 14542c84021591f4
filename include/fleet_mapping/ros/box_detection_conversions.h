#pragma once
// fleet_mapping/BoxDetection <-> the infrastructure core's 9 pixel keypoints (Objectron's order); CameraInfo -> a
// camera model; footprints <-> geometry_msgs/Polygon.
#include <geometry_msgs/Polygon.h>
#include <sensor_msgs/CameraInfo.h>

#include <array>
#include <string>
#include <vector>

#include "fleet_mapping/BoxDetection.h"
#include "fleet_mapping/infrastructure/box_keypoints.h"
#include "fleet_mapping/infrastructure/camera_model.h"

namespace fleet_mapping {
namespace ros_conv {

using BoxPixels = std::array<Eigen::Vector2d, infrastructure::kKeypoints>;

// The 9 pixel keypoints of a detection; false (why) when there are not 9 of each or one is not finite.
bool keypointsOf(const fleet_mapping::BoxDetection& d, BoxPixels& pixels, std::string& why);
// A detection of 9 pixel keypoints in an image of width x height (normalised ones filled in; no 3D keypoints).
fleet_mapping::BoxDetection toBoxDetectionMsg(const std::string& label, double score, const BoxPixels& pixels, int width,
                                              int height);

// Pinhole intrinsics from a CameraInfo's K (distortion ignored: rectified images); false (why) when unusable.
bool intrinsicsOf(const sensor_msgs::CameraInfo& info, PinholeIntrinsics& k, std::string& why);
geometry_msgs::Polygon toPolygonMsg(const std::vector<Eigen::Vector2d>& points);
std::vector<Eigen::Vector2d> fromPolygonMsg(const geometry_msgs::Polygon& p);

}  // namespace ros_conv
}  // namespace fleet_mapping
