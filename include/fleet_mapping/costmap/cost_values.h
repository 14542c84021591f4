#pragma once
// costmap_2d's cost values and its translation between costs and nav_msgs/OccupancyGrid values, so a
// costmap published here reads the same in rviz and in any costmap_2d client.
#include <cstdint>

namespace fleet_mapping {
namespace costmap {

constexpr uint8_t kFreeSpace = 0;
constexpr uint8_t kInscribed = 253;      // the robot's centre here means a collision
constexpr uint8_t kLethal = 254;         // an obstacle
constexpr uint8_t kNoInformation = 255;  // unknown

// costmap_2d's publisher table: 0 -> 0, 1..252 -> 1..98, 253 -> 99, 254 -> 100, 255 -> -1.
int8_t costToOccupancy(uint8_t cost);
// Its inverse for a costmap that arrives as an OccupancyGrid (1..98 back to the lowest cost of the step).
uint8_t occupancyToCost(int8_t value);

}  // namespace costmap
}  // namespace fleet_mapping
