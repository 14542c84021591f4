#include "fleet_mapping/mapping/map_canvas.h"

#include <algorithm>

namespace fleet_mapping {
namespace mapping {

bool MapCanvas::cover(const CellBox& b) {
  if (b.empty()) return false;
  if (cells_.empty()) return cells_ = b.grown(margin_), true;
  if (b.x0 >= cells_.x0 && b.y0 >= cells_.y0 && b.x1 <= cells_.x1 && b.y1 <= cells_.y1) return false;
  // Only the sides the tiles crossed move, each to the margin beyond them.
  if (b.x0 < cells_.x0) cells_.x0 = b.x0 - margin_;
  if (b.y0 < cells_.y0) cells_.y0 = b.y0 - margin_;
  if (b.x1 > cells_.x1) cells_.x1 = b.x1 + margin_;
  if (b.y1 > cells_.y1) cells_.y1 = b.y1 + margin_;
  return true;
}

}  // namespace mapping
}  // namespace fleet_mapping
