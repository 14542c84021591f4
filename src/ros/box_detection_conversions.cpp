#include "fleet_mapping/ros/box_detection_conversions.h"

#include <cmath>

namespace fleet_mapping {
namespace ros_conv {

namespace fi = infrastructure;

bool keypointsOf(const fleet_mapping::BoxDetection& d, BoxPixels& pixels, std::string& why) {
  if (d.u.size() != fi::kKeypoints || d.v.size() != fi::kKeypoints) {
    why = "needs 9 keypoints (u " + std::to_string(d.u.size()) + ", v " + std::to_string(d.v.size()) + ")";
    return false;
  }
  for (int k = 0; k < fi::kKeypoints; ++k) {
    if (!std::isfinite(d.u[k]) || !std::isfinite(d.v[k])) return why = "keypoint " + std::to_string(k) + " is not finite", false;
    pixels[k] = {d.u[k], d.v[k]};
  }
  return true;
}

fleet_mapping::BoxDetection toBoxDetectionMsg(const std::string& label, double score, const BoxPixels& pixels, int width,
                                              int height) {
  fleet_mapping::BoxDetection d;
  d.label = label;
  d.score = static_cast<float>(score);
  for (const Eigen::Vector2d& p : pixels) {
    d.u.push_back(p.x()), d.v.push_back(p.y());
    d.u_normalized.push_back(p.x() / width), d.v_normalized.push_back(p.y() / height);
  }
  return d;
}

bool intrinsicsOf(const sensor_msgs::CameraInfo& info, PinholeIntrinsics& k, std::string& why) {
  const auto& K = info.K;
  if (!(K[0] > 0.0) || !(K[4] > 0.0) || !std::isfinite(K[0]) || !std::isfinite(K[4]) || !std::isfinite(K[2]) ||
      !std::isfinite(K[5]))
    return why = "CameraInfo K has no usable focal length", false;
  if (info.width == 0 || info.height == 0) return why = "CameraInfo has no image size", false;
  k.fx = K[0], k.fy = K[4], k.cx = K[2], k.cy = K[5];
  k.width = static_cast<int>(info.width), k.height = static_cast<int>(info.height);
  return true;
}

geometry_msgs::Polygon toPolygonMsg(const std::vector<Eigen::Vector2d>& points) {
  geometry_msgs::Polygon out;
  for (const Eigen::Vector2d& p : points) {
    geometry_msgs::Point32 q;
    q.x = static_cast<float>(p.x()), q.y = static_cast<float>(p.y());
    out.points.push_back(q);
  }
  return out;
}

std::vector<Eigen::Vector2d> fromPolygonMsg(const geometry_msgs::Polygon& p) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& q : p.points) out.emplace_back(q.x, q.y);
  return out;
}

}  // namespace ros_conv
}  // namespace fleet_mapping
