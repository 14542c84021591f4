#include "fleet_mapping/costmap/cost_values.h"

namespace fleet_mapping {
namespace costmap {

int8_t costToOccupancy(uint8_t cost) {
  if (cost == kFreeSpace) return 0;
  if (cost == kInscribed) return 99;
  if (cost == kLethal) return 100;
  if (cost == kNoInformation) return -1;
  return static_cast<int8_t>(1 + (97 * (cost - 1)) / 251);
}

uint8_t occupancyToCost(int8_t value) {
  if (value < 0) return kNoInformation;
  if (value == 0) return kFreeSpace;
  if (value >= 100) return kLethal;
  if (value == 99) return kInscribed;
  // The smallest cost that the table sends to this value: ceil((value - 1) * 251 / 97) + 1.
  return static_cast<uint8_t>(1 + ((value - 1) * 251 + 96) / 97);
}

}  // namespace costmap
}  // namespace fleet_mapping
