#pragma once
// How good is a map against ground truth (same resolution, map frame)? Precision: mapped obstacles that are
// within `tolerance` cells of a true one. Recall: true obstacles the sensor could have seen (within
// tolerance of a known cell) that have a mapped obstacle within tolerance. Coverage: true free cells known.
// Truth cells of -1 (outside the building) count for nothing.
#include <cstddef>

#include "fleet_mapping/common/occupancy_grid.h"

namespace fleet_mapping {
namespace mapping {

struct MapAccuracy {
  double precision = 0.0, recall = 0.0, coverage = 0.0;
  double iou = 0.0;  // occupied IoU with the same tolerance: TP / (TP + FP + FN)
  size_t mapped_occupied = 0, truth_occupied_observed = 0, truth_free = 0;
};

MapAccuracy evaluateMap(const OccupancyGridData& map, const OccupancyGridData& truth, int tolerance_cells = 2);

}  // namespace mapping
}  // namespace fleet_mapping
