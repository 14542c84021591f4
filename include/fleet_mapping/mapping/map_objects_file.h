#pragma once
// The objects kept on a map, saved beside it as <base>_objects.yaml (map frame, metres):
//   objects: [{name: bin, position: [x, y, z], belief: 0.8}, ...]
// Written to a temporary file and renamed, like the map itself.
#include <string>
#include <vector>

#include "fleet_mapping/mapping/mapper.h"

namespace fleet_mapping {
namespace mapping {

std::string mapObjectsPath(const std::string& map_base);  // <base>_objects.yaml

// Writes the file (an empty list too); returns its path. Throws MapFileError.
std::string saveMapObjects(const std::vector<MapObject>& objects, const std::string& map_base);

// Reads one; throws MapFileError naming the file and the entry.
std::vector<MapObject> loadMapObjects(const std::string& path);

}  // namespace mapping
}  // namespace fleet_mapping
