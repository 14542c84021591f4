#pragma once
// Exact squared Euclidean distances (in cells²) over a box of a costmap to the nearest cell whose cost is a
// source: what inflation, the planner's unknown-space surcharge and its escape from the inscribed zone measure.
// Felzenszwalb and Huttenlocher's two-pass transform in integers (column runs, then the lower envelope of
// parabolas along rows): about twice as fast as OpenCV's DIST_MASK_PRECISE here, and exact.
#include <array>
#include <cstdint>
#include <initializer_list>
#include <utility>
#include <vector>

#include "fleet_mapping/costmap/costmap.h"

namespace fleet_mapping {
namespace costmap {

struct DistanceField {
  static constexpr int32_t kFar = 1 << 30;  // no source in the box
  CellBox box;                              // the cells measured (sources outside it are not seen)
  std::vector<int32_t> d2;                  // box.width() per row
  int32_t squared(int x, int y) const { return d2[static_cast<size_t>(y - box.y0) * box.width() + (x - box.x0)]; }
};

using CostSet = std::array<bool, 256>;  // which costs count as sources
constexpr int kMaxFieldWidth = 1 << 15;  // cells: the widest box (with its margin) a field is measured over
CostSet costSet(std::initializer_list<uint8_t> costs);

// The cells of box, to sources in box or up to margin cells outside it. Distances beyond max_cells (at most
// 2^14) are not needed by the caller: they may come out as kFar. Rows up to kMaxFieldWidth cells wide (else throws).
DistanceField distanceField(const Costmap& c, const CellBox& box, const CostSet& sources, int max_cells = 1 << 14,
                            int margin = 0);
// The same into out, reusing its memory (a caller that measures often saves the page faults of a fresh field).
void distanceField(const Costmap& c, const CellBox& box, const CostSet& sources, int max_cells, int margin,
                   DistanceField& out);
bool anyCost(const Costmap& c, const CellBox& box, const CostSet& costs);  // some cell of box has one

// The cells of box to the nearest of a few source cells (x, y), those beyond max_cells as kFar: time grows with
// the box's area and the sources' columns, not with a window around the box (inflation folding in new obstacles).
void sparseDistanceField(std::vector<std::pair<int, int>> sources, const CellBox& box, int max_cells, DistanceField& out);

}  // namespace costmap
}  // namespace fleet_mapping
