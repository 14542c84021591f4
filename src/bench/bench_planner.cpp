// Planner figures, one per line: ms per plan (median) for five far-apart start/goal pairs on the Willow
// Garage map (../shared/data, 1165x945 at 0.05 m) and on a 1000x1000 grid of rooms (10 m at 1 cm), with a
// plain 4-connected BFS over the same cells as the speed floor and an exact 8-connected Dijkstra for the
// optimal length, in the same run; and a 2 m plan at 1 cm.
#include <algorithm>
#include <chrono>

#include "bench_util.h"
#include <cstdio>
#include <fstream>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include "fleet_mapping/planning/grid_search.h"
#include "fleet_mapping/planning/ompl_planner.h"
#include "fleet_mapping/planning/wavefront_planner.h"

namespace fm = fleet_mapping;
namespace fp = fleet_mapping::planning;
using fm_bench::Clock;

namespace {

using fm_bench::median;
using fm_bench::msSince;

// map_server image semantics: dark occupied, light free, the rest (205) unknown.
fm::OccupancyGridData fromImage(const cv::Mat& img, double res) {
  fm::OccupancyGridData g;
  g.width = img.cols, g.height = img.rows, g.resolution = res;
  g.data.resize(static_cast<size_t>(g.width) * g.height);
  for (int r = 0; r < img.rows; ++r)
    for (int c = 0; c < img.cols; ++c) {
      const int v = img.at<uint8_t>(r, c);
      g.data[static_cast<size_t>(img.rows - 1 - r) * g.width + c] = v < 100 ? 100 : (v > 230 ? 0 : -1);
    }
  return g;
}

// 10 m x 10 m at 1 cm: a 4 x 4 block of 2.5 m rooms, 5 cm walls, a 1 m door in the middle of each wall.
fm::OccupancyGridData rooms() {
  fm::OccupancyGridData g;
  g.width = g.height = 1000, g.resolution = 0.01;
  g.data.assign(1000000, 0);
  auto wall = [&](int x, int y) { g.data[static_cast<size_t>(y) * 1000 + x] = 100; };
  for (int k = 0; k <= 4; ++k) {
    const int at = std::min(999, k * 250);
    for (int t = 0; t < 1000; ++t) {
      const bool door = (t % 250) > 75 && (t % 250) < 175 && k > 0 && k < 4;
      for (int d = 0; d < 5; ++d) {
        const int a = std::min(999, std::max(0, at + d - 2));
        if (!door) wall(a, t), wall(t, a);
      }
    }
  }
  return g;
}

// Free, uninflated cells near the given fractions of the map, reachable from one another.
std::vector<std::pair<Eigen::Vector2i, Eigen::Vector2i>> farPairs(const fp::CostWindow& w) {
  auto freeNear = [&](double fx, double fy) {
    const int cx = static_cast<int>(fx * w.width()), cy = static_cast<int>(fy * w.height());
    for (int r = 0; r < std::max(w.width(), w.height()); ++r)
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const int x = cx + dx, y = cy + dy;
          if (w.contains(x, y) && w.cost(x, y) == 0) return Eigen::Vector2i(x, y);
        }
    return Eigen::Vector2i(cx, cy);
  };
  const double f[5][4] = {{0.1, 0.1, 0.9, 0.9}, {0.9, 0.1, 0.1, 0.9}, {0.1, 0.5, 0.9, 0.5},
                          {0.5, 0.1, 0.5, 0.9}, {0.2, 0.8, 0.85, 0.2}};
  std::vector<std::pair<Eigen::Vector2i, Eigen::Vector2i>> out;
  for (const auto& p : f) out.emplace_back(freeNear(p[0], p[1]), freeNear(p[2], p[3]));
  return out;
}

Eigen::Vector2d centre(const fm::OccupancyGridData& g, const Eigen::Vector2i& c) {
  return g.origin + g.resolution * Eigen::Vector2d(c.x() + 0.5, c.y() + 0.5);
}

// A finished building map: unseen space beyond its walls is no reason to detour (the live default is).
fp::PlannerSettings staticMapSettings() {
  fp::PlannerSettings s;
  s.unknown_cost = 0;
  return s;
}

void bench(const char* name, const fm::OccupancyGridData& grid) {
  const fp::PlannerSettings s = staticMapSettings();
  fp::WavefrontPlanner planner(s), live{fp::PlannerSettings{}};
  const fp::CostWindow whole(grid, 0, 0, grid.width, grid.height, s);
  std::vector<double> ours, warm, floor, ratio, live_ratio;
  fp::PlannerSettings connect_s = s, star_s = s;
  connect_s.backend = "ompl_rrtconnect", star_s.backend = "ompl_rrtstar";
  star_s.ompl_time_limit = 1.0;
  const fp::OmplPlanner connect(connect_s), star(star_s);
  std::vector<double> connect_ms, connect_ratio, star_ratio;
  int pair = 0;
  for (const auto& [a, b] : farPairs(whole)) {
    std::vector<double> t_ours, t_warm, t_bfs;
    fp::Plan plan;
    int steps = -1;
    for (int rep = 0; rep < 5; ++rep) {
      auto t0 = Clock::now();
      plan = planner.plan(grid, centre(grid, a), centre(grid, b));  // a new map: inflate the windows
      t_ours.push_back(msSince(t0));
      t0 = Clock::now();
      plan = planner.plan(centre(grid, a), centre(grid, b));  // the same map again: windows reused
      t_warm.push_back(msSince(t0));
      t0 = Clock::now();
      steps = fp::bfs4Steps(whole, a, b);
      t_bfs.push_back(msSince(t0));
    }
    const double optimal = fp::dijkstra8Length(whole, a, b) * grid.resolution;
    ++pair;
    if (!plan.ok() || steps < 0 || optimal <= 0.0) {
      std::printf("# %s pair %d: %s (bfs steps %d)\n", name, pair, plan.message.c_str(), steps);
      continue;
    }
    auto t0 = Clock::now();
    const fp::Plan rc = connect.plan(grid, centre(grid, a), centre(grid, b));
    connect_ms.push_back(msSince(t0));
    const fp::Plan rs = star.plan(grid, centre(grid, a), centre(grid, b));
    if (rc.ok()) connect_ratio.push_back(rc.length / optimal);
    if (rs.ok()) star_ratio.push_back(rs.length / optimal);
    ours.push_back(median(t_ours)), warm.push_back(median(t_warm)), floor.push_back(median(t_bfs));
    ratio.push_back(plan.length / optimal);
    const fp::Plan lp = live.plan(grid, centre(grid, a), centre(grid, b));
    if (lp.ok()) live_ratio.push_back(lp.length / optimal);
    std::printf("# %s pair %d: %.1f m, %d windows, %.2f ms new map, %.2f ms same map (bfs floor %.2f ms), "
                "length / optimal %.3f\n", name, pair, plan.length, plan.windows, ours.back(), warm.back(),
                floor.back(), ratio.back());
  }
  if (ours.empty()) return;
  std::printf("%s_plan_new_map_ms_median: %.2f ms\n", name, median(ours));
  std::printf("%s_plan_same_map_ms_median: %.2f ms\n", name, median(warm));
  std::printf("%s_bfs4_floor_ms_median: %.2f ms\n", name, median(floor));
  std::printf("%s_plan_new_map_over_bfs_floor: %.2f x\n", name, median(ours) / median(floor));
  std::printf("%s_plan_same_map_over_bfs_floor: %.2f x\n", name, median(warm) / median(floor));
  std::printf("%s_length_over_optimal_max: %.3f ratio\n", name, *std::max_element(ratio.begin(), ratio.end()));
  std::printf("%s_length_over_optimal_median: %.3f ratio\n", name, median(ratio));
  if (!live_ratio.empty())
    std::printf("%s_live_defaults_length_over_optimal_max: %.3f ratio\n", name,
                *std::max_element(live_ratio.begin(), live_ratio.end()));
  std::printf("%s_ompl_rrtconnect_ms_median: %.1f ms\n", name, median(connect_ms));
  if (!connect_ratio.empty())
    std::printf("%s_ompl_rrtconnect_length_over_optimal_median: %.3f ratio\n", name, median(connect_ratio));
  std::printf("%s_ompl_rrtstar_solved: %zu of %zu count\n", name, star_ratio.size(), ours.size());
  if (!star_ratio.empty())
    std::printf("%s_ompl_rrtstar_1s_length_over_optimal_median: %.3f ratio\n", name, median(star_ratio));
}

void benchShort(const fm::OccupancyGridData& grid) {
  fp::WavefrontPlanner planner(staticMapSettings());
  std::vector<double> t, t_warm;
  fp::Plan plan;
  for (int rep = 0; rep < 50; ++rep) {
    auto t0 = Clock::now();
    plan = planner.plan(grid, {3.0, 3.3}, {4.7, 4.4});  // 2.0 m apart, inside one room
    t.push_back(msSince(t0));
    t0 = Clock::now();
    plan = planner.plan({3.0, 3.3}, {4.7, 4.4});
    t_warm.push_back(msSince(t0));
  }
  std::printf("short_2m_plan_new_map_ms_median: %.3f ms\n", median(t));
  std::printf("short_2m_plan_same_map_ms_median: %.3f ms\n", median(t_warm));
  std::printf("short_2m_plan_status: %s\n", plan.message.c_str());
}

}  // namespace

int main() {
  cv::setNumThreads(1);  // one core, like the BFS floor
  const std::string map = std::string(FM_SOURCE_DIR) + "/../shared/data/maps/willow/navigation_stage_willow-full-0.05.pgm";
  const cv::Mat img = cv::imread(map, cv::IMREAD_GRAYSCALE);
  if (img.empty()) std::printf("willow: skipped (no ../shared/data)\n");
  else bench("willow", fromImage(img, 0.05));
  const fm::OccupancyGridData r = rooms();
  bench("rooms_1cm", r);
  benchShort(r);
  return 0;
}
