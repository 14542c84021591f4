#pragma once
// Frontiers: free cells of a map that border unknown space (nav_msgs/OccupancyGrid values: -1 unknown, 0..100;
// occupied at or above occupied_threshold). The detectors give frontier points; the filter turns them into
// frontiers a robot can be sent to, each with the information it would gain there.
#include <Eigen/Core>
#include <vector>

#include "fleet_mapping/common/occupancy_grid.h"

namespace fleet_mapping {
namespace exploration {

constexpr int kOccupiedThreshold = 50;

inline bool isUnknown(int8_t v) { return v < 0; }
inline bool isFree(int8_t v) { return v >= 0 && v < kOccupiedThreshold; }
inline bool isOccupied(int8_t v) { return v >= kOccupiedThreshold; }

// A free cell with an unknown 4-neighbour (cells outside the grid count as unknown).
bool isFrontierCell(const OccupancyGridData& g, int x, int y);

struct Frontier {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // map frame, a frontier cell's centre
  double gain = 0.0;                                 // m2 of unknown space the camera would see from there
  int cells = 0;                                     // frontier cells it stands for (0: unknown)
};

}  // namespace exploration
}  // namespace fleet_mapping
