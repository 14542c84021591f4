// Scores a saved map (map_server yaml, map frame = world frame) against a simulator world's ground truth.
// Usage: map_accuracy WORLD.yaml MAP.yaml ROBOT [OVERLAY.png]
//   prints precision / recall (within 2 cells) / coverage / occupied IoU, one figure per line, and how far the
//   objects saved with the map (MAP_objects.yaml) are from the world's; the overlay
//   shows the map in grey with true obstacles green where mapped and red where missed.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "fleet_mapping/common/map_file.h"
#include "fleet_mapping/eval/mapping_run.h"
#include "fleet_mapping/mapping/map_objects_file.h"
#include "fleet_mapping/sim/world_loader.h"

namespace fm = fleet_mapping;

namespace {

cv::Mat overlay(const fm::OccupancyGridData& map, const fm::OccupancyGridData& truth) {
  cv::Mat img(map.height, map.width, CV_8UC3);
  const int ox = static_cast<int>(std::lround((map.origin.x() - truth.origin.x()) / truth.resolution));
  const int oy = static_cast<int>(std::lround((map.origin.y() - truth.origin.y()) / truth.resolution));
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      const int8_t v = map.at(x, y);
      const uint8_t g = v < 0 ? 205 : static_cast<uint8_t>(255 - v * 255 / 100);
      cv::Vec3b c(g, g, g);
      const int tx = x + ox, ty = y + oy;
      if (truth.inside(tx, ty) && truth.at(tx, ty) == 100 && v >= 0) c = v >= 50 ? cv::Vec3b(0, 170, 0) : cv::Vec3b(0, 0, 230);
      img.at<cv::Vec3b>(map.height - 1 - y, x) = c;
    }
  return img;
}

// The objects saved with the map (<base>_objects.yaml, if there), each against the nearest world object of its
// name: a comment line each, then the count and the worst placement error.
void scoreObjects(const fm::sim::World& world, const std::string& map_yaml) {
  const std::string base = map_yaml.size() > 5 ? map_yaml.substr(0, map_yaml.size() - 5) : map_yaml;
  if (!std::ifstream(fm::mapping::mapObjectsPath(base))) return;
  double worst = 0.0;
  const auto objects = fm::mapping::loadMapObjects(fm::mapping::mapObjectsPath(base));
  for (const auto& o : objects) {
    double best = 1e9;
    for (const auto& w : world.objects)
      if (w.name == o.name) best = std::min(best, (w.position - o.position).head<2>().norm());
    std::printf("# object %s at (%.3f, %.3f), belief %.2f: %s\n", o.name.c_str(), o.position.x(), o.position.y(), o.belief,
                best < 1e9 ? (std::to_string(best) + " m from the world's nearest " + o.name).c_str() : "no such object in the world");
    worst = std::max(worst, best);
  }
  std::printf("objects_on_map: %zu count\n", objects.size());
  if (!objects.empty()) std::printf("object_placement_error_max: %.3f m\n", worst);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: map_accuracy WORLD.yaml MAP.yaml ROBOT [OVERLAY.png]\n");
    return 2;
  }
  try {
    const fm::sim::World world = fm::sim::loadWorldFile(argv[1]);
    const fm::OccupancyGridData map = fm::loadMapFile(argv[2]);
    const fm::sim::RobotSpawn* spawn = world.findRobot(argv[3]);
    if (!spawn) throw std::runtime_error(std::string("no robot '") + argv[3] + "' in the world file");
    const double band_low = 0.05, band_high = 0.34;  // the mapper's floor clearance and the URDF's height
    const fm::OccupancyGridData truth = fm::eval::groundTruthGrid(world, map.resolution, band_low, band_high, spawn->pose);
    const fm::mapping::MapAccuracy a = fm::mapping::evaluateMap(map, truth);
    std::printf("precision: %.4f ratio\nrecall: %.4f ratio\ncoverage: %.4f ratio\noccupied_iou: %.4f ratio\n",
                a.precision, a.recall, a.coverage, a.iou);
    std::printf("mapped_occupied_cells: %zu count\ntruth_occupied_observed_cells: %zu count\n", a.mapped_occupied,
                a.truth_occupied_observed);
    scoreObjects(world, argv[2]);
    if (argc > 4 && !cv::imwrite(argv[4], overlay(map, truth))) throw std::runtime_error("cannot write the overlay");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "map_accuracy: %s\n", e.what());
    return 1;
  }
  return 0;
}
