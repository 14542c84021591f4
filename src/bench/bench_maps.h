#pragma once
// Maps and map updates shared by the benchmark programs.
#include <algorithm>
#include <optional>
#include <random>
#include <string>

#include "fleet_mapping/common/map_file.h"
#include "fleet_mapping/common/occupancy_grid.h"
#include "fleet_mapping/costmap/costmap.h"

namespace fm_bench {

namespace fm = fleet_mapping;
namespace fc = fleet_mapping::costmap;

// The Willow Garage map (1165x945 at 0.05 m) in ../shared/data, next to the source tree.
inline std::string willowPath() {
  return std::string(FM_SOURCE_DIR) + "/../shared/data/maps/willow/navigation_stage_willow-full-0.05.pgm";
}

// The Willow Garage map through the package's map-image loader, with the benchmarks' rules since they began: a
// pixel below 100 occupied, above 230 free, the rest unknown (map_server's defaults would also free 206..230).
// nullopt without ../shared/data.
inline std::optional<fm::OccupancyGridData> loadWillow() {
  fm::MapImageRules rules;
  rules.resolution = 0.05;
  rules.occupied_thresh = 1.0 - 99.5 / 255.0, rules.free_thresh = 1.0 - 230.5 / 255.0;
  try {
    return fm::loadMapImage(willowPath(), rules);
  } catch (const fm::MapFileError&) {
    return std::nullopt;
  }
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
