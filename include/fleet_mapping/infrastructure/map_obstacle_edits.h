#pragma once
// The static map kept current with the obstacles the cameras placed: an obstacle that moved is cleared from where
// the map had it and marked where it is now; one taken out is cleared. Walls are never erased: the margin around
// the footprint loses only the occupied cells joined to the footprint's and not to anything beyond the margin;
// inside the footprint, a cell on a line of occupied cells that leaves the cleared area at both ends stays. A footprint larger
// than max_side is refused (a fit gone wrong, not an object).
// Every source map that arrives (a mapper republishes) gets all edits again. Cells: 0 free, 100 occupied.
#include <array>
#include <map>
#include <vector>

#include "fleet_mapping/common/grid_patch.h"
#include "fleet_mapping/common/occupancy_grid.h"

namespace fleet_mapping {
namespace infrastructure {

using Footprint = std::vector<Eigen::Vector2d>;

struct MapEditSettings {
  double clear_margin = 0.1;     // m: the cleared area is the old footprint grown by this (estimate and mapping error)
  double max_side = 4.0;         // m: a footprint with a longer side is refused
  int occupied_threshold = 50;   // source cells at or above are occupied
  void validate() const;         // throws SettingsError naming the field
};

struct EditCounts {
  size_t cleared = 0, marked = 0;
  size_t kept = 0;       // occupied cells left as walls in all the areas cleared
  bool refused = false;  // a footprint too large or not finite: nothing changed
};

class MapObstacleEdits {
 public:
  explicit MapObstacleEdits(const MapEditSettings& s = {});

  // A new source map (all edits applied to it again).
  void setSource(const OccupancyGridData& map);
  // Obstacle id is at footprint now; previous: where the source map has it, when the editor never placed it.
  // Returns what changed in the map (cells).
  EditCounts place(unsigned id, const Footprint& footprint, const Footprint* previous = nullptr);
  EditCounts remove(unsigned id);  // gone: cleared where it was

  bool hasMap() const { return !map_.data.empty(); }
  const OccupancyGridData& map() const { return map_; }
  CellBox lastChange() const { return changed_; }  // cells touched by the last place/remove/setSource

 private:
  struct Edits {
    std::vector<Footprint> cleared;  // every place it left
    Footprint current;
    bool placed = false;
  };
  bool usable(const Footprint& f) const;
  void replay();
  void clear(const Footprint& f);
  void keepTouchingRing(const CellBox& box, std::vector<uint8_t>& in);
  void spreadInRing(const CellBox& box, std::vector<uint8_t>& in, std::vector<Eigen::Vector2i>& todo, uint8_t value);
  void keepWalls(const CellBox& box, std::vector<uint8_t>& in);
  void mark(const Footprint& f);
  bool occupied(const OccupancyGridData& m, int x, int y) const;
  EditCounts diff(const OccupancyGridData& before, const std::vector<const Footprint*>& touched);

  MapEditSettings s_;
  OccupancyGridData source_, map_;
  std::map<unsigned, Edits> edits_;
  CellBox changed_;
  size_t kept_ = 0;  // wall cells kept by the last replay
};

}  // namespace infrastructure
}  // namespace fleet_mapping
