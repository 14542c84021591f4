#include "fleet_mapping/sim/world_loader.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "fleet_mapping/common/map_file.h"

namespace fleet_mapping {
namespace sim {
namespace {

// Walks the YAML tree keeping the field path and file name, so errors can say where they are.
class Reader {
 public:
  Reader(std::string source, std::string base_dir) : source_(std::move(source)), base_dir_(std::move(base_dir)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& field, const std::string& why) const {
    const int line = at.Mark().line >= 0 ? at.Mark().line + 1 : 0;
    throw WorldError(source_ + ":" + std::to_string(line) + ": " + field + ": " + why);
  }

  void keys(const YAML::Node& map, const std::string& field, const std::set<std::string>& allowed) const {
    if (!map.IsMap()) fail(map, field, "expected a mapping of keys to values");
    for (const auto& kv : map) {
      const std::string k = kv.first.as<std::string>();
      if (!allowed.count(k)) fail(kv.first, join(field, k), "unknown field");
    }
  }

  double number(const YAML::Node& map, const std::string& field, const std::string& key) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, join(field, key), "missing (a number is required)");
    return toNumber(n, join(field, key));
  }

  double number(const YAML::Node& map, const std::string& field, const std::string& key, double fallback) const {
    return map[key] ? toNumber(map[key], join(field, key)) : fallback;
  }

  double positive(const YAML::Node& map, const std::string& field, const std::string& key, double fallback) const {
    const double v = number(map, field, key, fallback);
    if (!(v > 0.0)) fail(map[key] ? map[key] : map, join(field, key), "must be > 0");
    return v;
  }

  Eigen::VectorXd numbers(const YAML::Node& map, const std::string& field, const std::string& key, int n) const {
    const YAML::Node v = map[key];
    const std::string f = join(field, key);
    if (!v) fail(map, f, "missing (a list of " + std::to_string(n) + " numbers is required)");
    if (!v.IsSequence() || static_cast<int>(v.size()) != n)
      fail(v, f, "expected a list of " + std::to_string(n) + " numbers");
    Eigen::VectorXd out(n);
    for (int i = 0; i < n; ++i) out[i] = toNumber(v[i], f + "[" + std::to_string(i) + "]");
    return out;
  }

  std::string text(const YAML::Node& map, const std::string& field, const std::string& key) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, join(field, key), "missing (a string is required)");
    if (!n.IsScalar() || n.as<std::string>().empty()) fail(n, join(field, key), "expected a non-empty string");
    return n.as<std::string>();
  }

  YAML::Node list(const YAML::Node& root, const std::string& key) const {
    const YAML::Node n = root[key];
    if (n && !n.IsSequence() && !n.IsNull()) fail(n, key, "expected a list");
    return n;
  }

  std::string resolve(const std::string& p) const { return p.empty() || p[0] == '/' ? p : base_dir_ + "/" + p; }
  static std::string join(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }
  static std::string item(const std::string& list, size_t i) { return list + "[" + std::to_string(i) + "]"; }

 private:
  double toNumber(const YAML::Node& n, const std::string& field) const {
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
      fail(n, field, "expected a finite number, got '" + (n.IsScalar() ? n.as<std::string>() : "a structure") + "'");
    return v;
  }

  std::string source_, base_dir_;
};

struct Defaults {
  double wall_height = 2.5;
  double wall_thickness = 0.1;
};

void readWalls(const Reader& r, const YAML::Node& root, const Defaults& d, World& w) {
  const YAML::Node walls = r.list(root, "walls");
  for (size_t i = 0; walls && i < walls.size(); ++i) {
    const YAML::Node n = walls[i];
    const std::string f = Reader::item("walls", i);
    r.keys(n, f, {"from", "to", "height", "thickness"});
    const Eigen::Vector2d a = r.numbers(n, f, "from", 2), b = r.numbers(n, f, "to", 2);
    const double h = r.positive(n, f, "height", d.wall_height), t = r.positive(n, f, "thickness", d.wall_thickness);
    const double len = (b - a).norm();
    if (len < 1e-6) r.fail(n, f + ".to", "wall has zero length (from == to)");
    const double yaw = std::atan2(b.y() - a.y(), b.x() - a.x());
    w.prisms.push_back(Prism::box(0.5 * (a + b), Eigen::Vector2d(len + t, t), yaw, 0.0, h, "wall"));
  }
}

void readBoxes(const Reader& r, const YAML::Node& root, World& w) {
  const YAML::Node boxes = r.list(root, "boxes");
  for (size_t i = 0; boxes && i < boxes.size(); ++i) {
    const YAML::Node n = boxes[i];
    const std::string f = Reader::item("boxes", i);
    r.keys(n, f, {"name", "center", "size", "yaw", "z"});
    const Eigen::Vector3d s = r.numbers(n, f, "size", 3);
    if ((s.array() <= 0.0).any()) r.fail(n["size"], f + ".size", "every dimension must be > 0");
    const double z = r.number(n, f, "z", 0.0);
    const std::string name = n["name"] ? r.text(n, f, "name") : "box" + std::to_string(i);
    w.prisms.push_back(Prism::box(r.numbers(n, f, "center", 2), s.head<2>(), r.number(n, f, "yaw", 0.0), z,
                                  z + s.z(), "box/" + name));
  }
}

void readCylinders(const Reader& r, const YAML::Node& root, World& w) {
  const YAML::Node cyl = r.list(root, "cylinders");
  for (size_t i = 0; cyl && i < cyl.size(); ++i) {
    const YAML::Node n = cyl[i];
    const std::string f = Reader::item("cylinders", i);
    r.keys(n, f, {"name", "center", "radius", "height", "z"});
    const double z = r.number(n, f, "z", 0.0);
    const double radius = r.positive(n, f, "radius", 0.0), h = r.positive(n, f, "height", 0.0);
    const std::string name = n["name"] ? r.text(n, f, "name") : "cylinder" + std::to_string(i);
    w.prisms.push_back(Prism::cylinder(r.numbers(n, f, "center", 2), radius, z, z + h, "cylinder/" + name));
  }
}

// A table is a top slab on four legs: a short robot sees the legs, a tall one a block.
void readTables(const Reader& r, const YAML::Node& root, World& w) {
  const YAML::Node tables = r.list(root, "tables");
  for (size_t i = 0; tables && i < tables.size(); ++i) {
    const YAML::Node n = tables[i];
    const std::string f = Reader::item("tables", i);
    r.keys(n, f, {"name", "center", "size", "height", "top_thickness", "leg_size", "yaw"});
    const Eigen::Vector2d c = r.numbers(n, f, "center", 2), s = r.numbers(n, f, "size", 2);
    if ((s.array() <= 0.0).any()) r.fail(n["size"], f + ".size", "every dimension must be > 0");
    const double h = r.positive(n, f, "height", 0.75), top = r.positive(n, f, "top_thickness", 0.04);
    const double leg = r.positive(n, f, "leg_size", 0.05), yaw = r.number(n, f, "yaw", 0.0);
    if (top >= h) r.fail(n, f + ".top_thickness", "must be smaller than height");
    if (2 * leg >= s.minCoeff()) r.fail(n, f + ".leg_size", "legs do not fit under the top");
    const std::string name = n["name"] ? r.text(n, f, "name") : "table" + std::to_string(i);
    w.prisms.push_back(Prism::box(c, s, yaw, h - top, h, "table/" + name + "/top"));
    const double cs = std::cos(yaw), sn = std::sin(yaw);
    for (int corner = 0; corner < 4; ++corner) {
      const double lx = (corner & 1 ? 1 : -1) * (0.5 * s.x() - 0.5 * leg);
      const double ly = (corner & 2 ? 1 : -1) * (0.5 * s.y() - 0.5 * leg);
      const Eigen::Vector2d at = c + Eigen::Vector2d(cs * lx - sn * ly, sn * lx + cs * ly);
      w.prisms.push_back(Prism::box(at, Eigen::Vector2d(leg, leg), yaw, 0.0, h - top, "table/" + name + "/leg"));
    }
  }
}

void readObjects(const Reader& r, const YAML::Node& root, World& w) {
  const YAML::Node objects = r.list(root, "objects");
  std::set<std::string> names;
  for (const WorldObject& o : w.objects) names.insert(o.name);  // from the world this one extends
  for (size_t i = 0; objects && i < objects.size(); ++i) {
    const YAML::Node n = objects[i];
    const std::string f = Reader::item("objects", i);
    r.keys(n, f, {"name", "shape", "label", "center", "size", "radius", "height", "yaw", "z"});
    WorldObject o;
    o.name = r.text(n, f, "name");
    if (n["label"]) o.label = r.text(n, f, "label");
    if (!names.insert(o.name).second) r.fail(n["name"], f + ".name", "duplicate object name '" + o.name + "'");
    o.shape = r.text(n, f, "shape");
    if (o.label.empty()) o.label = o.shape;
    const Eigen::Vector2d c = r.numbers(n, f, "center", 2);
    const double z = r.number(n, f, "z", 0.0);
    o.position = Eigen::Vector3d(c.x(), c.y(), z);
    if (o.shape == "box") {
      const Eigen::Vector3d s = r.numbers(n, f, "size", 3);
      if ((s.array() <= 0.0).any()) r.fail(n["size"], f + ".size", "every dimension must be > 0");
      w.prisms.push_back(Prism::box(c, s.head<2>(), r.number(n, f, "yaw", 0.0), z, z + s.z(), "object/" + o.name));
    } else if (o.shape == "cylinder") {
      const double radius = r.positive(n, f, "radius", 0.0), h = r.positive(n, f, "height", 0.0);
      w.prisms.push_back(Prism::cylinder(c, radius, z, z + h, "object/" + o.name));
    } else {
      r.fail(n["shape"], f + ".shape", "unknown shape '" + o.shape + "' (box or cylinder)");
    }
    w.objects.push_back(o);
  }
}

// Walls from a map image: dark pixels (below occupied_below, 0..255) are wall cells.
void readMapImage(const Reader& r, const YAML::Node& root, const Defaults& d, World& w) {
  const YAML::Node n = root["map_image"];
  if (!n) return;
  const std::string f = "map_image";
  r.keys(n, f, {"image", "resolution", "origin", "occupied_below", "height", "crop"});
  const std::string path = r.resolve(r.text(n, f, "image"));
  MapImageRules rules;  // the map loader's: a pixel darker than occupied_below (0..255) is occupied, here a wall
  rules.resolution = r.positive(n, f, "resolution", 0.05);
  rules.occupied_thresh = 1.0 - (r.number(n, f, "occupied_below", 90.0) - 0.5) / 255.0;
  rules.free_thresh = 0.0;
  OccupancyGridData img;
  try {
    img = loadMapImage(path, rules);
  } catch (const MapFileError& e) {
    r.fail(n["image"], f + ".image", e.what());
  }
  if (n["crop"]) {  // [column, row, width, height] in pixels from the image's top left: a part of a large plan
    const Eigen::VectorXd c = r.numbers(n, f, "crop", 4);
    const bool inside = c.minCoeff() >= 0.0 && c[2] >= 1.0 && c[3] >= 1.0 && c[0] + c[2] <= img.width && c[1] + c[3] <= img.height;
    const int x = inside ? static_cast<int>(c[0]) : 0, top = inside ? static_cast<int>(c[1]) : 0;
    const int cw = inside ? static_cast<int>(c[2]) : 0, ch = inside ? static_cast<int>(c[3]) : 0;
    if (!inside)
      r.fail(n["crop"], f + ".crop", "must lie inside the " + std::to_string(img.width) + " x " + std::to_string(img.height) + " image");
    img = cropGrid(img, x, img.height - top - ch, cw, ch);
  }
  std::vector<uint8_t> occ(img.data.size());
  for (size_t i = 0; i < occ.size(); ++i) occ[i] = img.data[i] == 100;
  const Eigen::Vector2d origin = n["origin"] ? Eigen::Vector2d(r.numbers(n, f, "origin", 2)) : Eigen::Vector2d::Zero();
  w.grid_walls = GridWalls(img.width, img.height, rules.resolution, origin, r.positive(n, f, "height", d.wall_height), std::move(occ));
}

void readRobots(const Reader& r, const YAML::Node& root, World& w) {
  static const std::regex valid_name("[A-Za-z][A-Za-z0-9_]*");
  const YAML::Node robots = r.list(root, "robots");
  for (size_t i = 0; robots && i < robots.size(); ++i) {
    const YAML::Node n = robots[i];
    const std::string f = Reader::item("robots", i);
    r.keys(n, f, {"name", "pose"});
    RobotSpawn s;
    s.name = r.text(n, f, "name");
    if (!std::regex_match(s.name, valid_name)) r.fail(n["name"], f + ".name", "not a valid ROS name");
    if (w.findRobot(s.name)) r.fail(n["name"], f + ".name", "duplicate robot name '" + s.name + "'");
    const Eigen::Vector3d p = r.numbers(n, f, "pose", 3);
    s.pose = {p.x(), p.y(), p.z()};
    w.robots.push_back(s);
  }
}

void readCameras(const Reader& r, const YAML::Node& root, World& w) {
  const YAML::Node cams = r.list(root, "cameras");
  for (size_t i = 0; cams && i < cams.size(); ++i) {
    const YAML::Node n = cams[i];
    const std::string f = Reader::item("cameras", i);
    r.keys(n, f, {"name", "position", "rpy", "target", "width", "height", "hfov_deg"});
    InfrastructureCamera c;
    c.name = r.text(n, f, "name");
    if (!std::regex_match(c.name, std::regex("[A-Za-z][A-Za-z0-9_]*"))) r.fail(n["name"], f + ".name", "not a valid ROS name");
    c.position = r.numbers(n, f, "position", 3);
    if (n["rpy"] && n["target"]) r.fail(n, f, "give rpy or target, not both");
    c.rpy = n["rpy"] ? Eigen::Vector3d(r.numbers(n, f, "rpy", 3)) : Eigen::Vector3d::Zero();
    c.has_target = static_cast<bool>(n["target"]);
    if (c.has_target) c.target = r.numbers(n, f, "target", 3);
    if (c.has_target && (c.target - c.position).norm() < 1e-6) r.fail(n["target"], f + ".target", "equals the position");
    c.width = static_cast<int>(r.positive(n, f, "width", 640));
    c.height = static_cast<int>(r.positive(n, f, "height", 480));
    c.hfov_deg = r.positive(n, f, "hfov_deg", 60.0);
    w.cameras.push_back(c);
  }
}

// The world named by `extends`, at most 8 files deep (a file that extends itself is refused, not looped).
World loadBase(const Reader& r, const YAML::Node& root) {
  static thread_local int depth = 0;
  if (depth >= 8) r.fail(root["extends"], "extends", "more than 8 files deep (does a file extend itself?)");
  ++depth;
  try {
    World w = loadWorldFile(r.resolve(r.text(root, "", "extends")));
    --depth;
    return w;
  } catch (...) {
    --depth;
    throw;
  }
}

}  // namespace

World parseWorld(const std::string& yaml_text, const std::string& source, const std::string& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw WorldError(source + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  const Reader r(source, base_dir);
  if (!root.IsMap()) r.fail(root, "(top level)", "expected a mapping with walls, boxes, tables, objects, robots...");
  r.keys(root, "", {"extends", "name", "wall_height", "wall_thickness", "walls", "map_image", "boxes", "cylinders", "tables",
                    "objects", "robots", "cameras"});
  World w;
  if (root["extends"]) w = loadBase(r, root);  // then this file adds to it
  w.name = root["name"] ? r.text(root, "", "name") : source;
  Defaults d;
  d.wall_height = r.positive(root, "", "wall_height", d.wall_height);
  d.wall_thickness = r.positive(root, "", "wall_thickness", d.wall_thickness);
  readWalls(r, root, d, w);
  readMapImage(r, root, d, w);
  readBoxes(r, root, w);
  readCylinders(r, root, w);
  readTables(r, root, w);
  readObjects(r, root, w);
  readRobots(r, root, w);
  readCameras(r, root, w);
  return w;
}

World loadWorldFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw WorldError(path + ": cannot open world file");
  std::stringstream ss;
  ss << in.rdbuf();
  const auto slash = path.rfind('/');
  return parseWorld(ss.str(), path, slash == std::string::npos ? "." : path.substr(0, slash));
}

}  // namespace sim
}  // namespace fleet_mapping
