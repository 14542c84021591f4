#include "fleet_mapping/exploration/frontier.h"

namespace fleet_mapping {
namespace exploration {

bool isFrontierCell(const OccupancyGridData& g, int x, int y) {
  if (!g.inside(x, y) || !isFree(g.at(x, y))) return false;
  for (const auto& [dx, dy] : {std::pair<int, int>{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
    if (!g.inside(x + dx, y + dy) || isUnknown(g.at(x + dx, y + dy))) return true;
  return false;
}

}  // namespace exploration
}  // namespace fleet_mapping
