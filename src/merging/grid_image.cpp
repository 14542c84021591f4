#include "fleet_mapping/merging/grid_image.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace fleet_mapping {
namespace merging {

std::string gridProblem(const OccupancyGridData& g) {
  if (g.width <= 0 || g.height <= 0) return "empty grid (" + std::to_string(g.width) + "x" + std::to_string(g.height) + ")";
  if (g.data.size() != static_cast<size_t>(g.width) * g.height)
    return "data has " + std::to_string(g.data.size()) + " cells, width * height is " +
           std::to_string(static_cast<size_t>(g.width) * g.height);
  if (!(g.resolution >= 1e-3 && g.resolution <= 10.0)) return "resolution must be 0.001..10 m (is " + std::to_string(g.resolution) + ")";
  if (!std::isfinite(g.origin.x()) || !std::isfinite(g.origin.y())) return "origin is not finite";
  if (g.yaw != 0.0) return "rotated origin (yaw " + std::to_string(g.yaw) + " rad): the merger takes axis-aligned grids";
  if (std::none_of(g.data.begin(), g.data.end(), [](int8_t v) { return v >= 0; })) return "nothing known (all cells unknown)";
  return "";
}

OccupancyGridData cropToKnown(const OccupancyGridData& g, int padding) {
  int x0 = g.width, y0 = g.height, x1 = -1, y1 = -1;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x)
      if (g.at(x, y) >= 0) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  OccupancyGridData out;
  out.resolution = g.resolution;
  if (x1 < 0) return out;
  x0 -= padding, y0 -= padding, x1 += padding, y1 += padding;
  out.width = x1 - x0 + 1, out.height = y1 - y0 + 1;
  out.origin = g.origin + g.resolution * Eigen::Vector2d(x0, y0);
  out.data.assign(static_cast<size_t>(out.width) * out.height, -1);
  for (int y = std::max(0, y0); y <= std::min(g.height - 1, y1); ++y)
    for (int x = std::max(0, x0); x <= std::min(g.width - 1, x1); ++x)
      out.data[static_cast<size_t>(y - y0) * out.width + (x - x0)] = g.at(x, y);
  return out;
}

OccupancyGridData resampled(const OccupancyGridData& g, double resolution) {
  if (std::abs(resolution - g.resolution) < 1e-9 * g.resolution) return g;
  const int whole = static_cast<int>(std::floor(resolution / g.resolution + 1e-6));
  if (whole >= 2) return resampled(maxPooled(g, whole), resolution);  // coarser: keep walls thinner than a cell
  const double k = g.resolution / resolution;
  const cv::Size size(std::max(1, static_cast<int>(std::lround(g.width * k))), std::max(1, static_cast<int>(std::lround(g.height * k))));
  cv::Mat out;
  cv::resize(cellImage(g), out, size, 0, 0, cv::INTER_NEAREST);
  return gridFromCellImage(out, resolution, g.origin);
}

OccupancyGridData maxPooled(const OccupancyGridData& g, int f) {
  if (f <= 1) return g;
  OccupancyGridData out;
  out.resolution = g.resolution * f, out.origin = g.origin;
  out.width = (g.width + f - 1) / f, out.height = (g.height + f - 1) / f;
  out.data.assign(static_cast<size_t>(out.width) * out.height, -1);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      int8_t& o = out.data[static_cast<size_t>(y / f) * out.width + x / f];
      o = std::max(o, g.at(x, y));  // -1 (unknown) loses to every known value
    }
  return out;
}

cv::Mat cellImage(const OccupancyGridData& g) {
  cv::Mat img(g.height, g.width, CV_8U);
  for (int y = 0; y < g.height; ++y) {
    uint8_t* row = img.ptr<uint8_t>(y);
    for (int x = 0; x < g.width; ++x) {
      const int8_t v = g.at(x, y);
      row[x] = v < 0 ? kUnknownCell : static_cast<uint8_t>(std::min<int>(v, 100));
    }
  }
  return img;
}

OccupancyGridData gridFromCellImage(const cv::Mat& cells, double resolution, const Eigen::Vector2d& origin) {
  OccupancyGridData g;
  g.width = cells.cols, g.height = cells.rows, g.resolution = resolution, g.origin = origin;
  g.data.resize(static_cast<size_t>(g.width) * g.height);
  for (int y = 0; y < g.height; ++y) {
    const uint8_t* row = cells.ptr<uint8_t>(y);
    for (int x = 0; x < g.width; ++x)
      g.data[static_cast<size_t>(y) * g.width + x] = row[x] > 100 ? int8_t(-1) : static_cast<int8_t>(row[x]);
  }
  return g;
}

cv::Mat featureImage(const cv::Mat& cells, int occupied_threshold) {
  cv::Mat img(cells.size(), CV_8U);
  for (int y = 0; y < cells.rows; ++y) {
    const uint8_t* in = cells.ptr<uint8_t>(y);
    uint8_t* out = img.ptr<uint8_t>(y);
    for (int x = 0; x < cells.cols; ++x)
      out[x] = in[x] == kUnknownCell ? 128 : (in[x] >= occupied_threshold ? 0 : 255);
  }
  cv::GaussianBlur(img, img, cv::Size(3, 3), 0.0);
  return img;
}

}  // namespace merging
}  // namespace fleet_mapping
