#pragma once
// How far a map is turned against the ground truth: its walls laid onto the truth's by the merger's chamfer
// refinement (wall_agreement.h) from where they stand, on 2 cm copies, down to 1/64 deg. A map drawn while its pose estimate
// drifted in heading comes out turned by about that drift.
#include "fleet_mapping/common/occupancy_grid.h"

namespace fleet_mapping {
namespace eval {

// Both grids in one frame (the map's frame is the world's). Radians, positive counter-clockwise.
double mapRotationAgainst(const OccupancyGridData& map, const OccupancyGridData& truth, double resolution = 0.02);

}  // namespace eval
}  // namespace fleet_mapping
