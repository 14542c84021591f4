#pragma once
// Merged cells: every grid warped into the global frame (nearest cell) and the known values of each cell
// combined by mean, median or max (max: any grid's wall wins).
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "fleet_mapping/common/occupancy_grid.h"
#include "fleet_mapping/common/pose2d.h"

namespace fleet_mapping {
namespace merging {

struct PlacedGrid {
  const OccupancyGridData* grid = nullptr;
  Pose2D global_T_grid;  // the grid's frame in the global frame
};

constexpr double kMaxComposedCells = double(1 << 26);  // a merged grid larger than this is not made (8192^2)
// At `resolution` (m), covering every placed grid; empty when none, or when it would exceed kMaxComposedCells.
OccupancyGridData composeGrids(const std::vector<PlacedGrid>& grids, double resolution, const std::string& mode);

// One placed grid as a cell image (0..100, kUnknownCell) over the cells of `frame` (its size, origin, resolution).
cv::Mat warpInto(const PlacedGrid& grid, const OccupancyGridData& frame);

// The merged grid in grey with each grid's walls in its own colour (BGR, +y up as map_server images are).
cv::Mat drawOverlay(const std::vector<PlacedGrid>& grids, const OccupancyGridData& merged, int occupied_threshold);

}  // namespace merging
}  // namespace fleet_mapping
