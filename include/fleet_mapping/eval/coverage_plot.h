#pragma once
// Coverage over time as a PNG: one line per run (colour by robot count, thick RRT, thin the wavefront baseline),
// time on x, coverage 0..1 on y, the 95 % line dashed. bench_exploration's runs and the demo's report.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace fleet_mapping {
namespace eval {

struct CoverageCurve {
  int robots = 1;
  bool rrt = true;
  std::vector<std::pair<double, double>> points;  // (s, fraction)
};

inline const char* kCoverageLegend = "(red 1, green 2, blue 3 robots; thick RRT, thin wavefront; dashed 95 %; time s)";

inline bool writeCoveragePlot(const std::vector<CoverageCurve>& curves, const std::string& title, const std::string& path,
                              const std::string& legend = kCoverageLegend) {
  const int w = 900, h = 520, left = 60, bottom = 50, top = 40, right = 20;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  double t_max = 1.0;
  for (const CoverageCurve& c : curves)
    if (!c.points.empty()) t_max = std::max(t_max, c.points.back().first);
  auto px = [&](double t, double f) {
    return cv::Point(left + static_cast<int>((w - left - right) * t / t_max), h - bottom - static_cast<int>((h - bottom - top) * f));
  };
  cv::rectangle(img, px(0, 0), px(t_max, 1), cv::Scalar(0, 0, 0), 1);
  for (double t = 0; t <= t_max; t += 60.0)
    cv::putText(img, std::to_string(static_cast<int>(t)), px(t, 0) + cv::Point(-10, 20), cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0});
  for (int k = 0; k <= 10; k += 2)
    cv::putText(img, std::to_string(k * 10) + "%", px(0, k / 10.0) + cv::Point(-50, 5), cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0});
  for (double t = 0; t < t_max; t += t_max / 60) cv::line(img, px(t, 0.95), px(std::min(t_max, t + t_max / 120), 0.95), {128, 128, 128});
  const cv::Scalar colour[4] = {{0, 0, 0}, {40, 40, 220}, {40, 160, 40}, {220, 90, 20}};  // BGR: 1 red, 2 green, 3 blue
  for (const CoverageCurve& c : curves)
    for (size_t i = 1; i < c.points.size(); ++i)
      cv::line(img, px(c.points[i - 1].first, c.points[i - 1].second), px(c.points[i].first, c.points[i].second),
               colour[std::clamp(c.robots, 0, 3)], c.rrt ? 2 : 1, cv::LINE_AA);
  cv::putText(img, title + "  " + legend,
              cv::Point(left, 25), cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0});
  return cv::imwrite(path, img);
}

}  // namespace eval
}  // namespace fleet_mapping
