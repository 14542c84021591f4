#include "fleet_mapping/common/grid_patch.h"

#include <algorithm>

namespace fleet_mapping {

CellBox CellBox::clipped(int width, int height) const {
  return {std::max(0, x0), std::max(0, y0), std::min(width, x1), std::min(height, y1)};
}

CellBox CellBox::united(const CellBox& o) const {
  if (o.empty()) return *this;
  if (empty()) return o;
  return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
}

std::string GridPatch::problemFor(int grid_width, int grid_height) const {
  if (width <= 0 || height <= 0) return "empty patch (" + std::to_string(width) + "x" + std::to_string(height) + ")";
  if (data.size() != static_cast<size_t>(width) * static_cast<size_t>(height))
    return "patch data has " + std::to_string(data.size()) + " cells, width * height is " +
           std::to_string(static_cast<size_t>(width) * height);
  if (x < 0 || y < 0 || x + width > grid_width || y + height > grid_height)
    return "patch [" + std::to_string(x) + ", " + std::to_string(y) + "] + " + std::to_string(width) + "x" +
           std::to_string(height) + " lies outside the " + std::to_string(grid_width) + "x" +
           std::to_string(grid_height) + " map";
  return "";
}

}  // namespace fleet_mapping
