// Costmap figures, one per line, with the robot's layers (config/costmap.yaml: static, inflation 0.65 m,
// cost_scaling_factor 7, the footprint's 0.53 m inscribed radius), on the Willow Garage map (../shared/data,
// 1165x945 at 0.05 m):
// - one update cycle (static patch + re-inflation of its box) after a 1 m x 1 m map change, on a 10 m x 10 m
//   crop of Willow split into 1 cm cells (1e6 cells, as the 1 cm mapper sees that floor) and a 20 m x 20 m one
//   (4e6): median and p90 over 41 changes (each the fastest of 3), a new 10 cm obstacle in each corner; and the
//   update that removes them again (the inflation layer folds new obstacles into the distance field it keeps,
//   but measures the surroundings of removed ones again);
// - a whole-map update of Willow (every layer reset: static copy and every cell re-inflated) over OpenCV's exact
//   distance transform of the same obstacles (DIST_MASK_PRECISE) in the same run, on one core and on all.
// - the camera-obstacle layer after 100 obstacles (0.2-1.0 m boxes, any yaw) all moved to new places on the 1e6-cell
//   crop: its own work (bounds, then its costs written over the union of their old and new places; each the
//   fastest of 3) and the whole update cycle with the static and inflation layers; medians over 21 moves.
// Every whole-map time is the fastest of 7 (this VM's neighbours make single runs vary by 2x), alternated.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <opencv2/imgproc.hpp>

#include "bench_maps.h"
#include "bench_util.h"
#include "fleet_mapping/costmap/camera_obstacle_layer.h"
#include "fleet_mapping/costmap/footprint.h"
#include "fleet_mapping/costmap/inflation_layer.h"
#include "fleet_mapping/costmap/layered_costmap.h"
#include "fleet_mapping/costmap/static_layer.h"

namespace fm = fleet_mapping;
namespace fc = fleet_mapping::costmap;
using fm_bench::Clock;
using fm_bench::fastest;
using fm_bench::msSince;

namespace {

constexpr int kReps = 7, kUpdates = 41;

// The robot's costmap (config/costmap.yaml) holding map.
struct RobotCostmap {
  explicit RobotCostmap(const fm::OccupancyGridData& map) {
    fc::StaticLayerSettings s;
    s.lethal_cost_threshold = 50;
    fc::InflationSettings i;
    i.inflation_radius = 0.65, i.cost_scaling_factor = 7.0;
    static_layer = std::make_shared<fc::StaticLayer>(s);
    layers.addLayer(static_layer, "static_layer");
    layers.addLayer(std::make_shared<fc::InflationLayer>(i), "inflation_layer");
    layers.setFootprint(fc::circleFootprint(0.543));
    static_layer->setMap(map);
    layers.updateMap(0, 0, 0);
  }
  fc::LayeredCostmap layers;
  std::shared_ptr<fc::StaticLayer> static_layer;
};

// ms of one update cycle after each of kUpdates 1 m patches, and after the patch that undoes it (its obstacles
// removed again): each the fastest of 3 (patch, update, undo, update).
struct UpdateTimes {
  std::vector<double> change, undo;
};
UpdateTimes updateTimes(const fm::OccupancyGridData& map) {
  RobotCostmap c(map);
  fm_bench::Updates u(map);
  UpdateTimes t;
  std::string why;
  for (int k = 0; k < kUpdates; ++k) {
    const fc::GridPatch p = u.next(), undo = u.restore(p);
    double best = 1e9, best_undo = 1e9;
    for (int rep = 0; rep < 3; ++rep) {
      auto t0 = Clock::now();
      c.static_layer->applyUpdate(p, why);
      c.layers.updateMap(0, 0, 0);
      best = std::min(best, msSince(t0));
      t0 = Clock::now();
      c.static_layer->applyUpdate(undo, why);
      c.layers.updateMap(0, 0, 0);
      best_undo = std::min(best_undo, msSince(t0));
    }
    t.change.push_back(best), t.undo.push_back(best_undo);
  }
  return t;
}

void benchUpdate(const char* name, const fm::OccupancyGridData& map) {
  const UpdateTimes t = updateTimes(map);
  std::printf("update_1m_on_%s_cells_ms: %.3f ms\n", name, fm_bench::median(t.change));
  std::printf("update_1m_on_%s_cells_ms_p90: %.3f ms\n", name, fm_bench::percentile(t.change, 0.9));
  std::printf("update_1m_obstacles_removed_on_%s_cells_ms: %.3f ms\n", name, fm_bench::median(t.undo));
}

// Whole-map inflation of Willow against OpenCV's exact distance transform of its lethal cells.
void benchWholeMap(const fm::OccupancyGridData& willow) {
  RobotCostmap c(willow);
  cv::Mat free_cells(willow.height, willow.width, CV_8U), dist;
  const std::vector<uint8_t>& costs = c.layers.costmap().costs();
  for (size_t i = 0; i < costs.size(); ++i) free_cells.data[i] = costs[i] == fc::kLethal ? 0 : 255;
  std::vector<double> ours, opencv, opencv_threads;
  for (int rep = 0; rep < kReps; ++rep) {
    auto t0 = Clock::now();
    for (const auto& layer : c.layers.layers()) layer->reset();  // as for a new map: every cell rewritten
    c.layers.updateMap(0, 0, 0);
    ours.push_back(msSince(t0));
    t0 = Clock::now();
    cv::distanceTransform(free_cells, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    opencv.push_back(msSince(t0));
    cv::setNumThreads(-1);  // and with every core OpenCV may use (it splits the transform's passes)
    t0 = Clock::now();
    cv::distanceTransform(free_cells, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    opencv_threads.push_back(msSince(t0));
    cv::setNumThreads(1);
  }
  const double a = fastest(ours), b = fastest(opencv), c_all = fastest(opencv_threads);
  std::printf("willow_inflation_ms: %.2f ms\n", a);
  std::printf("willow_opencv_distance_transform_ms: %.2f ms\n", b);
  std::printf("willow_inflation_over_distance_transform: %.2f ratio\n", a / b);
  std::printf("willow_opencv_distance_transform_all_threads_ms: %.2f ms\n", c_all);
  std::printf("willow_inflation_over_distance_transform_all_threads: %.2f ratio\n", a / c_all);
}

// A box of random size (0.2-1.0 m a side) and yaw somewhere on a w x h metre map.
fc::Polygon randomBox(std::mt19937& rng, double w, double h) {
  std::uniform_real_distribution<double> side(0.2, 1.0), x(0.5, w - 0.5), y(0.5, h - 0.5), yaw(-M_PI, M_PI);
  const double l = side(rng), b = side(rng), t = yaw(rng), cx = x(rng), cy = y(rng);
  fc::Polygon p;
  for (const auto& c : {Eigen::Vector2d(-l, -b), Eigen::Vector2d(l, -b), Eigen::Vector2d(l, b), Eigen::Vector2d(-l, b)})
    p.emplace_back(cx + 0.5 * (std::cos(t) * c.x() - std::sin(t) * c.y()), cy + 0.5 * (std::sin(t) * c.x() + std::cos(t) * c.y()));
  return p;
}

void benchCameraLayer(const fm::OccupancyGridData& map) {
  fc::LayeredCostmap costmap(true);
  auto st = std::make_shared<fc::StaticLayer>();
  auto cams = std::make_shared<fc::CameraObstacleLayer>();
  fc::InflationSettings inf;
  inf.inflation_radius = 0.65, inf.cost_scaling_factor = 7.0;
  auto inflation = std::make_shared<fc::InflationLayer>(inf);
  costmap.addLayer(st, "static"), costmap.addLayer(cams, "camera_obstacles"), costmap.addLayer(inflation, "inflation");
  costmap.setFootprint(fc::circleFootprint(0.53));
  st->setMap(map);
  std::mt19937 rng(11);
  const double w = map.width * map.resolution, h = map.height * map.resolution;
  auto moveAll = [&] {
    for (int i = 0; i < 100; ++i) cams->setObstacle("o" + std::to_string(i), randomBox(rng, w, h));
  };
  moveAll();
  costmap.updateMap(0, 0, 0);
  std::vector<double> layer, cycle;
  for (int rep = 0; rep < 21; ++rep) {
    moveAll();
    // The layer's own work, on a copy of the master.
    fc::Costmap master = costmap.costmap();
    auto t0 = Clock::now();
    fc::Bounds b;
    cams->updateBounds(0, 0, 0, b);
    const double bounds_ms = msSince(t0);
    const fc::CellBox box = master.cellsCovering({b.min_x, b.min_y}, {b.max_x, b.max_y});
    std::vector<double> t;
    for (int k = 0; k < 3; ++k) {
      t0 = Clock::now();
      cams->updateCosts(master, box);
      t.push_back(msSince(t0));
    }
    layer.push_back(bounds_ms + fastest(t));
    moveAll();  // the bounds above were taken: all 100 move again for the whole cycle
    t0 = Clock::now();
    costmap.updateMap(0, 0, 0);
    cycle.push_back(msSince(t0));
  }
  std::printf("camera_layer_100_obstacles_ms: %.3f ms\n", fm_bench::median(layer));
  std::printf("costmap_update_100_obstacles_ms: %.3f ms\n", fm_bench::median(cycle));
}

}  // namespace

int main() {
  cv::setNumThreads(1);  // one core, as the costmap node has (the whole-map figure also has OpenCV on all)
  const auto loaded = fm_bench::loadWillow();
  if (!loaded) {
    std::printf("willow: skipped (no ../shared/data next to the source tree)\n");
    return 0;
  }
  const fm::OccupancyGridData& willow = *loaded;
  benchUpdate("1e6", fm_bench::upsampledCrop(willow, 380, 300, 200, 200, 5));
  benchUpdate("4e6", fm_bench::upsampledCrop(willow, 380, 300, 400, 400, 5));
  benchWholeMap(willow);
  benchCameraLayer(fm_bench::upsampledCrop(willow, 380, 300, 200, 200, 5));
  return 0;
}
