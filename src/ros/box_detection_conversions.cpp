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

}  // namespace ros_conv
}  // namespace fleet_mapping
