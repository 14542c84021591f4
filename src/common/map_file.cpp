#include "fleet_mapping/common/map_file.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace fleet_mapping {
namespace {

std::string baseName(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string dirName(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

void renameInto(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw MapFileError(path + ": cannot write (rename failed)");
}

template <class T>
T field(const YAML::Node& root, const std::string& key, const std::string& file) {
  const YAML::Node n = root[key];
  if (!n) throw MapFileError(file + ": missing field '" + key + "'");
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw MapFileError(file + ":" + std::to_string(n.Mark().line + 1) + ": field '" + key + "' has the wrong type");
  }
}

}  // namespace

std::string saveMapFile(const OccupancyGridData& g, const std::string& base) {
  if (g.width <= 0 || g.height <= 0 || g.data.size() != static_cast<size_t>(g.width) * g.height)
    throw MapFileError(base + ": refusing to save an empty or inconsistent grid");
  cv::Mat img(g.height, g.width, CV_8U);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const int8_t v = g.at(x, y);
      img.at<uint8_t>(g.height - 1 - y, x) = v < 0 ? 205 : (v >= 65 ? 0 : (v <= 19 ? 254 : 205));
    }
  const std::string pgm = base + ".pgm", yaml = base + ".yaml";
  if (!cv::imwrite(pgm + ".tmp.pgm", img)) throw MapFileError(pgm + ": cannot write");
  renameInto(pgm + ".tmp.pgm", pgm);
  {
    std::ofstream out(yaml + ".tmp");
    char origin[128];
    std::snprintf(origin, sizeof origin, "[%.6f, %.6f, %.6f]", g.origin.x(), g.origin.y(), g.yaw);
    out << "image: " << baseName(pgm) << "\nresolution: " << g.resolution << "\norigin: " << origin
        << "\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    if (!out) throw MapFileError(yaml + ": cannot write");
  }
  renameInto(yaml + ".tmp", yaml);
  return yaml;
}

OccupancyGridData loadMapFile(const std::string& yaml_path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::Exception& e) {
    throw MapFileError(yaml_path + ": " + e.what());
  }
  if (!root.IsMap()) throw MapFileError(yaml_path + ": not a YAML mapping of image, resolution, origin, ...");
  OccupancyGridData g;
  g.resolution = field<double>(root, "resolution", yaml_path);
  if (!(g.resolution > 0.0) || !std::isfinite(g.resolution)) throw MapFileError(yaml_path + ": resolution must be > 0");
  const auto origin = field<std::vector<double>>(root, "origin", yaml_path);
  if (origin.size() < 2) throw MapFileError(yaml_path + ": origin needs [x, y, yaw]");
  for (double v : origin)
    if (!std::isfinite(v)) throw MapFileError(yaml_path + ": origin values must be finite");
  MapImageRules rules;
  rules.resolution = g.resolution;
  rules.origin = Eigen::Vector2d(origin[0], origin[1]);
  rules.negate = root["negate"] ? field<int>(root, "negate", yaml_path) != 0 : false;
  if (root["occupied_thresh"]) rules.occupied_thresh = field<double>(root, "occupied_thresh", yaml_path);
  if (root["free_thresh"]) rules.free_thresh = field<double>(root, "free_thresh", yaml_path);
  std::string image = field<std::string>(root, "image", yaml_path);
  if (image.empty() || image[0] != '/') image = dirName(yaml_path) + "/" + image;
  try {
    OccupancyGridData map = loadMapImage(image, rules);
    map.yaw = origin.size() > 2 ? origin[2] : 0.0;  // map_server keeps the yaw in the origin's orientation
    return map;
  } catch (const MapFileError& e) {
    throw MapFileError(yaml_path + ": " + e.what());
  }
}

OccupancyGridData loadMapImage(const std::string& image, const MapImageRules& rules) {
  if (!(rules.resolution > 0.0) || !std::isfinite(rules.resolution)) throw MapFileError(image + ": resolution must be > 0");
  cv::Mat img = cv::imread(image, cv::IMREAD_GRAYSCALE);
  if (img.empty()) throw MapFileError("cannot read image '" + image + "'");
  OccupancyGridData g;
  g.resolution = rules.resolution;
  g.origin = rules.origin;
  g.width = img.cols;
  g.height = img.rows;
  g.data.resize(static_cast<size_t>(g.width) * g.height);
  for (int row = 0; row < img.rows; ++row)
    for (int x = 0; x < img.cols; ++x) {
      const double v = img.at<uint8_t>(row, x) / 255.0;
      const double p = rules.negate ? v : 1.0 - v;  // map_server: darker = more occupied
      const int8_t out = p > rules.occupied_thresh ? 100 : (p < rules.free_thresh ? 0 : -1);
      g.data[static_cast<size_t>(img.rows - 1 - row) * g.width + x] = out;
    }
  return g;
}

}  // namespace fleet_mapping
