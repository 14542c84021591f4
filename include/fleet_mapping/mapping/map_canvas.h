#pragma once
// The cells a growing map is published over: they only grow, and when the mapped tiles outgrow them every side
// with less than a margin left beyond the tiles moves to that margin past them: the published map changes size
// (a whole map for every reader) seldom while the robot explores.
#include "fleet_mapping/common/grid_patch.h"

namespace fleet_mapping {
namespace mapping {

class MapCanvas {
 public:
  explicit MapCanvas(int margin_cells) : margin_(margin_cells) {}
  // Grows the canvas to hold bounds (absolute cells) when it does not; true when it grew.
  bool cover(const CellBox& bounds);
  const CellBox& cells() const { return cells_; }
  // Cell (x, y) lies inside the canvas with at least room cells to every side.
  bool holds(int x, int y, int room) const;
  int margin() const { return margin_; }
  void reset() { cells_ = {}; }  // a new map (loaded): the canvas starts again from it

 private:
  int margin_;
  CellBox cells_;
};

}  // namespace mapping
}  // namespace fleet_mapping
