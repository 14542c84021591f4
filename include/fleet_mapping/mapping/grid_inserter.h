#pragma once
// Puts a band scan into the grid: the cell of each obstacle gets a hit, every cell on the way gets a miss
// (log-odds, clamped). Each cell is updated at most once per scan, hits winning over misses.
#include <cstdint>
#include <vector>

#include "fleet_mapping/mapping/band_scan.h"
#include "fleet_mapping/mapping/mapper_settings.h"
#include "fleet_mapping/mapping/tiled_grid.h"

namespace fleet_mapping {
namespace mapping {

class GridInserter {
 public:
  explicit GridInserter(const MapperSettings& s);
  // Returns the number of cells updated.
  size_t insert(const BandScan& scan, TiledGrid& grid);

 private:
  bool firstVisit(int ix, int iy);  // per-scan de-duplication in a window around the sensor
  void clearRay(int x0, int y0, int x1, int y1, bool include_end, TiledGrid& grid, size_t& updated);

  MapperSettings s_;
  int hit_, miss_, lo_, hi_;  // int8 steps
  int half_ = 0, side_ = 0, cx_ = 0, cy_ = 0;
  uint32_t stamp_ = 0;
  std::vector<uint32_t> seen_;
};

}  // namespace mapping
}  // namespace fleet_mapping
