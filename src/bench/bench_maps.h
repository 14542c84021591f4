#pragma once
// Maps and map updates shared by the benchmark programs.
#include <algorithm>
#include <opencv2/core.hpp>
#include <random>
#include <string>

#include "fleet_mapping/common/occupancy_grid.h"
#include "fleet_mapping/costmap/costmap.h"

namespace fm_bench {

namespace fm = fleet_mapping;
namespace fc = fleet_mapping::costmap;

// map_server image semantics: dark occupied, light free, the rest (205) unknown.
inline fm::OccupancyGridData fromImage(const cv::Mat& img, double res) {
  fm::OccupancyGridData g;
  g.width = img.cols, g.height = img.rows, g.resolution = res;
  g.data.resize(g.cells());
  for (int r = 0; r < img.rows; ++r)
    for (int c = 0; c < img.cols; ++c) {
      const int v = img.at<uint8_t>(r, c);
      g.data[static_cast<size_t>(img.rows - 1 - r) * g.width + c] = v < 100 ? 100 : (v > 230 ? 0 : -1);
    }
  return g;
}

// The Willow Garage map (1165x945 at 0.05 m) in ../shared/data, next to the source tree.
inline std::string willowPath() {
  return std::string(FM_SOURCE_DIR) + "/../shared/data/maps/willow/navigation_stage_willow-full-0.05.pgm";
}

// The cells [x0, x0 + w) x [y0, y0 + h) of g, each split into factor x factor cells (a finer grid of the same
// walls, as the 1 cm mapper would see them).
inline fm::OccupancyGridData upsampledCrop(const fm::OccupancyGridData& g, int x0, int y0, int w, int h, int factor) {
  fm::OccupancyGridData out;
  out.width = w * factor, out.height = h * factor, out.resolution = g.resolution / factor;
  out.data.resize(out.cells());
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      out.data[static_cast<size_t>(y) * out.width + x] = g.at(x0 + x / factor, y0 + y / factor);
  return out;
}

// Live map updates: a 1 m x 1 m patch of the map somewhere, with a new 10 cm obstacle in each of its corners
// (the change spans the whole metre, as a patch the mapper publishes does).
class Updates {
 public:
  explicit Updates(const fm::OccupancyGridData& g) : g_(g), side_(static_cast<int>(1.0 / g.resolution)) {}
  fc::GridPatch next() {
    std::uniform_int_distribution<int> x(0, g_.width - side_), y(0, g_.height - side_);
    fc::GridPatch p = restore({x(rng_), y(rng_), side_, side_, {}});
    const int block = std::max(1, side_ / 10);
    for (int r = 0; r < block; ++r)
      for (int c = 0; c < block; ++c)
        for (int corner_r : {r, side_ - 1 - r})
          for (int corner_c : {c, side_ - 1 - c}) p.data[static_cast<size_t>(corner_r) * side_ + corner_c] = 100;
    return p;
  }
  fc::GridPatch restore(const fc::GridPatch& p) const {  // the map's own cells back
    fc::GridPatch q = p;
    q.data.resize(static_cast<size_t>(p.width) * p.height);
    for (int r = 0; r < p.height; ++r)
      for (int c = 0; c < p.width; ++c) q.data[static_cast<size_t>(r) * p.width + c] = g_.at(p.x + c, p.y + r);
    return q;
  }

 private:
  const fm::OccupancyGridData& g_;
  int side_;
  std::mt19937 rng_{7};
};

}  // namespace fm_bench
