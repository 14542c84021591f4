#include "fleet_mapping/common/depth_colormap.h"

#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace fleet_mapping {

cv::Mat colorizeDepth(const DepthImage& image, float min_depth, float max_depth) {
  cv::Mat grey(image.height, image.width, CV_8UC1);
  cv::Mat valid(image.height, image.width, CV_8UC1);
  const float span = std::max(1e-3f, max_depth - min_depth);
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      const float d = image.at(u, v);
      const bool ok = std::isfinite(d);
      const float t = ok ? std::min(1.0f, std::max(0.0f, (d - min_depth) / span)) : 0.0f;
      grey.at<uint8_t>(v, u) = static_cast<uint8_t>(255.0f * (1.0f - t));
      valid.at<uint8_t>(v, u) = ok ? 255 : 0;
    }
  }
  cv::Mat colour;
  cv::applyColorMap(grey, colour, cv::COLORMAP_TURBO);
  cv::Mat out = cv::Mat::zeros(colour.size(), colour.type());
  colour.copyTo(out, valid);
  return out;
}

bool writeImageAtomically(const std::string& path, const cv::Mat& image) {
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? ".png" : path.substr(dot);
  const std::string tmp = path + ".tmp" + ext;
  if (!cv::imwrite(tmp, image)) return false;
  return std::rename(tmp.c_str(), path.c_str()) == 0;
}

}  // namespace fleet_mapping
