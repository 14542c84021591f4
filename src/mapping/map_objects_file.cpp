#include "fleet_mapping/mapping/map_objects_file.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "fleet_mapping/common/map_file.h"

namespace fleet_mapping {
namespace mapping {

std::string mapObjectsPath(const std::string& map_base) { return map_base + "_objects.yaml"; }

std::string saveMapObjects(const std::vector<MapObject>& objects, const std::string& map_base) {
  const std::string path = mapObjectsPath(map_base), tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << "# objects recognised on the map (map frame, metres; belief 0..1)\nobjects:\n";
    char line[256];
    for (const auto& o : objects) {
      std::snprintf(line, sizeof line, "  - {name: \"%s\", position: [%.4f, %.4f, %.4f], belief: %.3f}\n", o.name.c_str(),
                    o.position.x(), o.position.y(), o.position.z(), o.belief);
      out << line;
    }
    if (objects.empty()) out << "  []\n";
    if (!out.flush()) throw MapFileError(tmp + ": cannot write");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw MapFileError(path + ": cannot write (rename failed)");
  return path;
}

std::vector<MapObject> loadMapObjects(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw MapFileError(path + ": " + e.what());
  }
  if (!root.IsMap()) throw MapFileError(path + ": not a YAML mapping with an 'objects' list");
  const YAML::Node list = root["objects"];
  if (!list || !(list.IsSequence() || list.IsNull())) throw MapFileError(path + ": no 'objects' list");
  std::vector<MapObject> out;
  for (size_t i = 0; list.IsSequence() && i < list.size(); ++i) {
    const YAML::Node o = list[i];
    try {
      MapObject m{o["name"].as<std::string>(), Eigen::Vector3d::Zero(), o["belief"].as<double>()};
      const auto p = o["position"].as<std::vector<double>>();
      if (p.size() != 3 || !std::isfinite(p[0] + p[1] + p[2]) || !std::isfinite(m.belief)) throw YAML::Exception(o.Mark(), "bad numbers");
      m.position = Eigen::Vector3d(p[0], p[1], p[2]);
      out.push_back(m);
    } catch (const YAML::Exception&) {
      throw MapFileError(path + ": object " + std::to_string(i + 1) + " needs name, position [x, y, z] and belief");
    }
  }
  return out;
}

}  // namespace mapping
}  // namespace fleet_mapping
