#pragma once
// Merged cells: every grid warped into the global frame (nearest cell) and the known values of each cell
// combined by mean, median or max (max: any grid's wall wins).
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

// At `resolution` (m), covering every placed grid; empty when none.
OccupancyGridData composeGrids(const std::vector<PlacedGrid>& grids, double resolution, const std::string& mode);

}  // namespace merging
}  // namespace fleet_mapping
