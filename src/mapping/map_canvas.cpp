#include "fleet_mapping/mapping/map_canvas.h"

#include <algorithm>

namespace fleet_mapping {
namespace mapping {

namespace {

// One side of the canvas when it grows: crossed by the tiles, or with less than the margin left beyond them, it
// moves to the margin past them (a new size is a whole map for every reader anyway); else it stays.
int grownSide(int side, int tiles, int margin, int direction) {
  return direction * (side - tiles) < margin ? tiles + direction * margin : side;
}

}  // namespace

bool MapCanvas::holds(int x, int y, int room) const {
  return !cells_.empty() && x >= cells_.x0 + room && y >= cells_.y0 + room && x < cells_.x1 - room && y < cells_.y1 - room;
}

bool MapCanvas::cover(const CellBox& b) {
  if (b.empty()) return false;
  if (cells_.empty()) return cells_ = b.grown(margin_), true;
  if (b.x0 >= cells_.x0 && b.y0 >= cells_.y0 && b.x1 <= cells_.x1 && b.y1 <= cells_.y1) return false;
  cells_ = {grownSide(cells_.x0, b.x0, margin_, -1), grownSide(cells_.y0, b.y0, margin_, -1),
            grownSide(cells_.x1, b.x1, margin_, 1), grownSide(cells_.y1, b.y1, margin_, 1)};
  return true;
}

}  // namespace mapping
}  // namespace fleet_mapping
