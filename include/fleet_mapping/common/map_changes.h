#pragma once
// What changed in a growing map since it was last sent: the tiles whose cells differ, as patches (the changed
// tiles of one tile row merged into runs, then runs merged where that adds the fewest cells until at most
// max_patches are left), or "send it whole" when its geometry changed. The mapper sends these
// as map_msgs/OccupancyGridUpdate instead of its whole grid every time.
#include <cstddef>
#include <string>
#include <vector>

#include "fleet_mapping/common/grid_patch.h"
#include "fleet_mapping/common/occupancy_grid.h"

namespace fleet_mapping {

struct MapDelta {
  bool whole = false;               // the first map, or a new size or origin: send the map itself
  std::vector<GridPatch> patches;   // else these (none: nothing changed)
  size_t cells() const;             // cells the patches carry
};

// The reader's side: writes the patch's cells into g; false (why set, g unchanged) when it does not fit g.
bool applyPatch(OccupancyGridData& g, const GridPatch& p, std::string& why);

class MapChanges {
 public:
  // tile: cells per tile side; max_patches: the most patches one take returns.
  explicit MapChanges(int tile = 16, int max_patches = 8);

  // Compares now with the map taken last, then keeps now as that map.
  MapDelta take(const OccupancyGridData& now);
  void forget() { have_ = false; }  // the next take is whole

 private:
  bool tileDiffers(const OccupancyGridData& now, int tx, int ty) const;
  std::vector<CellBox> changedRuns(const OccupancyGridData& now) const;
  std::vector<CellBox> fewest(std::vector<CellBox> boxes) const;
  GridPatch cut(const OccupancyGridData& now, const CellBox& b) const;

  int tile_, max_patches_;
  OccupancyGridData last_;
  bool have_ = false;
};

}  // namespace fleet_mapping
