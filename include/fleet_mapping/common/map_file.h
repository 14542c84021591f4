#pragma once
// map_server-compatible map files: a YAML (image, resolution, origin, negate, occupied_thresh, free_thresh)
// next to a PGM. Saving writes trinary images (0 occupied, 254 free, 205 unknown) via temp files + rename.
#include <stdexcept>
#include <string>

#include "fleet_mapping/common/occupancy_grid.h"

namespace fleet_mapping {

class MapFileError : public std::runtime_error {
 public:
  explicit MapFileError(const std::string& what) : std::runtime_error(what) {}
};

// Writes <base>.pgm and <base>.yaml; returns the yaml path. Throws MapFileError.
std::string saveMapFile(const OccupancyGridData& grid, const std::string& base);
// Reads a map_server yaml and its image (any format OpenCV reads; colour is averaged). Throws MapFileError
// naming the file and the field.
OccupancyGridData loadMapFile(const std::string& yaml_path);

}  // namespace fleet_mapping
