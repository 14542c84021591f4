// bench_exploration: 1, 2 and 3 robots exploring the office world (seeds 1-3) and the larger Willow offices world
// (seed 1; the simulator and the cores, no ROS, faster than real time), RRT detectors and the wavefront baseline in
// the same run; coverage of the area a robot can drive over, over time (results/exploration_coverage_*.png), time
// to 95 %, distance, idle time, collisions; and the RRT global detector's step on Willow Garage's map.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "bench_maps.h"
#include "bench_util.h"
#include "fleet_mapping/common/map_file.h"
#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/common/text_file.h"
#include "fleet_mapping/eval/coverage_plot.h"
#include "fleet_mapping/eval/exploration_run.h"
#include "fleet_mapping/exploration/rrt_frontier_detector.h"
#include "fleet_mapping/exploration/travel_distance.h"
#include "fleet_mapping/sim/sim_params.h"
#include "fleet_mapping/sim/world_loader.h"

namespace fm = fleet_mapping;
using fm_bench::Clock;
using fm_bench::median;
using fm_bench::msSince;

namespace {

struct Case {
  double time_to_95 = -1.0, coverage = 0.0;
};

Case runCase(const std::string& root, const std::string& world_name, int robots, bool rrt, int seed,
            double time_limit, unsigned& collisions, std::vector<fm::eval::CoverageCurve>& curves) {
  const fm::sim::World world = fm::sim::loadWorldFile(root + "/config/worlds/" + world_name + ".yaml");
  fm::eval::ExplorationRunOptions o;
  o.urdf_xml = fm::readTextFile(root + "/urdf/tracked_robot.urdf");
  // The small 160 x 120 camera (config/sim_bag.yaml) keeps 12 runs to minutes; every frame is mapped.
  o.sim = fm::sim::readSimSettings(fm::YamlParamSource::fromFile(root + "/config/sim_bag.yaml"));
  o.sim.drift = {};  // poses are the truth here: the run measures exploration
  o.frame_stride = 1;
  o.robots.clear();
  for (int i = 1; i <= robots; ++i) o.robots.push_back("robot" + std::to_string(i));
  o.explorer.rrt = rrt;
  o.time_limit = time_limit;
  o.sim.seed = static_cast<uint64_t>(seed), o.explorer.rrt_settings.seed = static_cast<uint64_t>(seed);
  const auto t0 = Clock::now();
  const fm::eval::ExplorationRunResult r = fm::eval::runExplorationInSim(world, o);
  const std::string tag = world_name + "_" + (rrt ? "rrt" : "wavefront") + "_" + std::to_string(robots) + "_seed" +
                          std::to_string(seed);
  std::printf("%s_time_to_95: %.1f s\n", tag.c_str(), r.time_to_target);
  std::printf("%s_final_coverage: %.3f fraction\n", tag.c_str(), r.final_coverage);
  std::printf("%s_ended_by_itself: %d bool\n", tag.c_str(), r.explored ? 1 : 0);
  std::printf("%s_duration: %.1f s\n", tag.c_str(), r.duration);
  std::printf("%s_distance: %.1f m\n", tag.c_str(), r.distance);
  std::printf("%s_idle_time: %.1f s\n", tag.c_str(), r.idle_time);
  std::printf("%s_goals: %zu count\n", tag.c_str(), r.goals);
  std::printf("%s_failed_goals: %zu count\n", tag.c_str(), r.failed_goals);
  std::printf("%s_collisions: %u count\n", tag.c_str(), r.collisions);
  std::printf("%s_robot_contacts: %u count\n", tag.c_str(), r.robot_contacts);
  std::printf("%s_wall_time: %.1f s\n", tag.c_str(), msSince(t0) / 1000.0);
  std::fflush(stdout);
  collisions += r.collisions;
  curves.push_back({robots, rrt, r.coverage});
  return {r.time_to_target, r.final_coverage};
}

// rrt_exploration's global detector: 16.5 ms per iteration on Willow (measured for issue 14).
void benchWillowGlobalDetector() {
  const std::string path = fm_bench::willowPath();
  if (!std::ifstream(path)) return (void)std::printf("willow_global_detector: skipped (no %s)\n", path.c_str());
  fm::MapImageRules rules;
  rules.resolution = 0.05;
  const fm::OccupancyGridData g = fm::loadMapImage(path, rules);
  const std::vector<uint8_t> standable = fm::exploration::standableCells(g, 0.5);
  Eigen::Vector2d start(0, 0);
  for (size_t i = standable.size() / 2; i < standable.size(); ++i)
    if (standable[i] && fm::exploration::isFree(g.data[i])) {
      start = g.centreOf({static_cast<int>(i % g.width), static_cast<int>(i / g.width)});
      break;
    }
  fm::exploration::RrtFrontierDetector rrt;
  rrt.reset(g, {start});
  std::vector<double> ms;
  for (int batch = 0; batch < 200; ++batch) {
    const auto t0 = Clock::now();
    rrt.grow(g, 100);
    ms.push_back(msSince(t0) / 100.0);
  }
  std::printf("willow_global_detector_iteration_ms_median: %.4f ms\n", median(ms));
  std::printf("willow_global_detector_tree_nodes: %zu count\n", rrt.nodes());
}

// Every case of a world: 1-3 robots, RRT and the wavefront, these seeds; its figures and coverage plot.
void benchWorld(const std::string& root, const std::string& world, const std::string& label, int seeds,
                double time_limit, unsigned& collisions) {
  double coverage_min = 1.0;
  int unfinished = 0;
  std::vector<double> one, three;  // RRT time to 95 % over the seeds
  std::vector<fm::eval::CoverageCurve> curves;
  for (const bool rrt : {true, false})
    for (int robots = 1; robots <= 3; ++robots)
      for (int seed = 1; seed <= seeds; ++seed) {  // the simulator's noise and the RRT's samples
        const Case c = runCase(root, world, robots, rrt, seed, time_limit, collisions, curves);
        coverage_min = std::min(coverage_min, c.coverage);
        unfinished += c.time_to_95 < 0.0;
        if (rrt && robots == 1 && c.time_to_95 > 0) one.push_back(c.time_to_95);
        if (rrt && robots == 3 && c.time_to_95 > 0) three.push_back(c.time_to_95);
      }
  if (!one.empty() && !three.empty())
    std::printf("%s_time_to_95_3_over_1_robot: %.2f ratio (medians over the seeds that reached 95 %%)\n", label.c_str(),
                median(three) / median(one));
  std::printf("%s_runs_below_95: %d count (of %d)\n", label.c_str(), unfinished, 6 * seeds);
  std::printf("%s_coverage_min: %.3f fraction\n", label.c_str(), coverage_min);
  const std::string plot = root + "/results/exploration_coverage_" + label + ".png";
  std::system(("mkdir -p '" + root + "/results'").c_str());
  if (!fm::eval::writeCoveragePlot(curves, world + ", " + std::to_string(6 * seeds) + " runs", plot))
    std::printf("coverage plot: cannot write %s\n", plot.c_str());
  std::fflush(stdout);
}

}  // namespace

int main() {
  const std::string root = FM_SOURCE_DIR;
  benchWillowGlobalDetector();
  unsigned collisions = 0;
  benchWorld(root, "office", "office", 3, 900.0, collisions);
  // The larger world: 27 m x 27 m of Willow Garage's offices (config/worlds/willow_offices.yaml), one seed.
  if (std::ifstream(root + "/../shared/data/maps/willow/navigation_stage_willow-full-0.05.pgm")) {
    std::printf("large: config/worlds/willow_offices.yaml\n");
    benchWorld(root, "willow_offices", "large", 1, 1800.0, collisions);  // one robot needs ~1100 s
  } else {
    std::printf("large: skipped (no ../shared/data/maps/willow beside this clone)\n");
  }
  std::printf("collisions: %u count\n", collisions);
  return 0;
}
