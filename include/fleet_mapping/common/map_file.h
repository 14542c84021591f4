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
// How an image's grey levels become cells: map_server's rules (p = 1 - v/255, or v/255 when negated;
// occupied above occupied_thresh, free below free_thresh, unknown between).
struct MapImageRules {
  double resolution = 0.05;                          // m per pixel
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // corner of the bottom-left pixel, metres
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
};

// Reads a map image (any format OpenCV reads, colour averaged) with those rules; the image's top row is the
// grid's last. Throws MapFileError.
OccupancyGridData loadMapImage(const std::string& image_path, const MapImageRules& rules);

// Reads a map_server yaml and its image (any format OpenCV reads; colour is averaged). Throws MapFileError
// naming the file and the field.
OccupancyGridData loadMapFile(const std::string& yaml_path);

}  // namespace fleet_mapping
