#pragma once
// A mapper's whole state on disk, so a mapper that died and was restarted goes on where it stopped: the map as
// map_server files (<base>.pgm, <base>.yaml), its objects (<base>_objects.yaml) and map -> odom
// (<base>_state.yaml). Each file is written beside and renamed into place: a kill mid-save leaves the last one.
#include <optional>
#include <string>
#include <vector>

#include "fleet_mapping/common/occupancy_grid.h"
#include "fleet_mapping/common/pose2d.h"
#include "fleet_mapping/mapping/map_objects_file.h"

namespace fleet_mapping {
namespace mapping {

struct MapperState {
  OccupancyGridData map;
  std::vector<MapObject> objects;
  Pose2D map_to_odom;
};

// Writes the three files; throws MapFileError when one cannot be written.
void saveMapperState(const MapperState& s, const std::string& base);

// The state saved at base; nullopt when nothing was saved there. Throws MapFileError when a file is bad.
std::optional<MapperState> loadMapperState(const std::string& base);

}  // namespace mapping
}  // namespace fleet_mapping
