#include "fleet_mapping/mapping/mapper_state_file.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/stat.h>

#include "fleet_mapping/common/map_file.h"

namespace fleet_mapping {
namespace mapping {
namespace {

std::string statePath(const std::string& base) { return base + "_state.yaml"; }

bool exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

void saveMapToOdom(const Pose2D& p, const std::string& path) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    char line[160];
    std::snprintf(line, sizeof line, "map_to_odom: [%.6f, %.6f, %.6f]  # x, y (m), yaw (rad)\n", p.x, p.y, p.yaw);
    out << "# the mapper's correction when it saved this map\n" << line;
    if (!out.flush()) throw MapFileError(tmp + ": cannot write");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw MapFileError(path + ": cannot write (rename failed)");
}

Pose2D loadMapToOdom(const std::string& path) {
  try {
    const YAML::Node v = YAML::LoadFile(path)["map_to_odom"];
    if (!v.IsSequence() || v.size() != 3) throw MapFileError(path + ": map_to_odom: expected [x, y, yaw]");
    const Pose2D p{v[0].as<double>(), v[1].as<double>(), v[2].as<double>()};
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw))
      throw MapFileError(path + ": map_to_odom is not finite");
    return p;
  } catch (const YAML::Exception& e) {
    throw MapFileError(path + ": " + e.what());
  }
}

}  // namespace

void saveMapperState(const MapperState& s, const std::string& base) {
  const std::filesystem::path dir = std::filesystem::path(base).parent_path();
  std::error_code ignored;  // a directory that cannot be made shows as the map that cannot be written
  if (!dir.empty()) std::filesystem::create_directories(dir, ignored);
  saveMapFile(s.map, base);
  saveMapObjects(s.objects, base);
  saveMapToOdom(s.map_to_odom, statePath(base));
}

std::optional<MapperState> loadMapperState(const std::string& base) {
  if (!exists(base + ".yaml")) return std::nullopt;
  MapperState s;
  s.map = loadMapFile(base + ".yaml");
  if (exists(mapObjectsPath(base))) s.objects = loadMapObjects(mapObjectsPath(base));
  if (exists(statePath(base))) s.map_to_odom = loadMapToOdom(statePath(base));
  return s;
}

}  // namespace mapping
}  // namespace fleet_mapping
