#pragma once
// Reads a world file (YAML). Every error names the file, the line and the field:
//   "office.yaml:14: walls[2].to: expected a list of 2 numbers".
#include <stdexcept>
#include <string>

#include "fleet_mapping/sim/world.h"

namespace fleet_mapping {
namespace sim {

class WorldError : public std::runtime_error {
 public:
  explicit WorldError(const std::string& what) : std::runtime_error(what) {}
};

// source names the text in messages; relative paths inside (map_image.image) resolve against base_dir.
World parseWorld(const std::string& yaml_text, const std::string& source, const std::string& base_dir);
World loadWorldFile(const std::string& path);

}  // namespace sim
}  // namespace fleet_mapping
