// Map accuracy in the simulator against the ground-truth world, with and without drift correction, over
// several seeds (drift and sensor noise differ per seed; a single run says little: IoU ranges 0.3-0.5).
// office: robot1 along config/demo_route.yaml (the demo drive); office_turn: robot2 turning on the spot
// (config/demo_route_robot2.yaml); office_depth_odometry: the demo drive with odom from the depth camera and the
// track commands instead of the wheels (only: the mapper not matching; corrected: the mapper matching too). Drift of config/sim.yaml, 1 cm maps. Per case: mean and worst over seeds
// of precision / recall / IoU (within 2 cells), the final pose error and the map's rotation against the truth.
// Usage: eval_mapping [--seeds N] [--case PREFIX] [results_dir]   (writes eval_<case>.png maps of the first seed)
#include <cstdio>
#include <cmath>
#include <cstring>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <yaml-cpp/yaml.h>

#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/common/text_file.h"
#include "fleet_mapping/eval/map_rotation.h"
#include "fleet_mapping/eval/mapping_run.h"
#include "fleet_mapping/sim/sim_params.h"
#include "fleet_mapping/sim/world_loader.h"

namespace fm = fleet_mapping;

namespace {

void savePicture(const fm::OccupancyGridData& g, const std::string& path) {
  cv::Mat img(g.height, g.width, CV_8U);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const int8_t v = g.at(x, y);
      img.at<uint8_t>(g.height - 1 - y, x) = v < 0 ? 205 : static_cast<uint8_t>(255 - v * 255 / 100);
    }
  cv::imwrite(path, img);
}

// Mean and worst of one figure over the seeds.
struct Spread {
  double sum = 0.0, lo = 1e300, hi = -1e300;
  int n = 0;
  void add(double v) { sum += v, lo = std::min(lo, v), hi = std::max(hi, v), ++n; }
  double mean() const { return n ? sum / n : 0.0; }
};

struct CaseFigures {
  Spread precision, recall, iou, pose, yaw, rotation, ms, matches, odometry_ms, lost, loops, wall_mean, wall_p95, search_ms, optimise_ms,
      render_ms;
};

void report(const std::string& name, const CaseFigures& f) {
  const char* c = name.c_str();
  std::printf("%s_precision_mean: %.4f ratio\n%s_recall_mean: %.4f ratio\n", c, f.precision.mean(), c, f.recall.mean());
  std::printf("%s_iou: %.4f ratio\n%s_iou_min: %.4f ratio\n", c, f.iou.mean(), c, f.iou.lo);
  std::printf("%s_final_pose_error: %.4f m\n%s_final_pose_error_max: %.4f m\n", c, f.pose.mean(), c, f.pose.hi);
  std::printf("%s_final_yaw_error: %.3f deg\n", c, f.yaw.mean());
  std::printf("%s_map_rotation: %.3f deg\n%s_map_rotation_max: %.3f deg\n", c, f.rotation.mean(), c, f.rotation.hi);
  std::printf("%s_matches_applied: %.0f count\n%s_per_frame_ms_median: %.2f ms\n", c, f.matches.mean(), c, f.ms.mean());
  if (f.loops.mean() > 0) {
    std::printf("%s_loops_closed: %.1f count\n", c, f.loops.mean());
    std::printf("%s_loop_search_ms_max: %.1f ms\n%s_loop_optimise_ms_max: %.1f ms\n%s_loop_render_ms_max: %.1f ms\n", c,
                f.search_ms.hi, c, f.optimise_ms.hi, c, f.render_ms.hi);
  }
  if (f.wall_mean.n) {
    std::printf("%s_wall_error_at_loop: %.4f m\n", c, f.wall_mean.mean());
    std::printf("%s_wall_error_at_loop_p95: %.4f m\n%s_wall_error_at_loop_p95_max: %.4f m\n", c, f.wall_p95.mean(), c, f.wall_p95.hi);
  }
  if (f.odometry_ms.n && f.odometry_ms.mean() > 0) {
    std::printf("%s_depth_odometry_ms_median: %.2f ms\n", c, f.odometry_ms.mean());
    std::printf("%s_depth_odometry_frames_lost: %.1f count\n", c, f.lost.mean());
  }
}

struct Case {
  const char* name;
  const char* robot;
  const char* route;  // config/<route>.yaml; "ring": round the loop world's corridor by a path follower; "willow":
                      // the robot's path of fleet demo run 5 in willow_offices (config/eval/willow_paths.yaml)
  bool drift, correction;
  bool depth = false;  // odometry from the depth camera and the track commands, not the wheels
  bool loops = false;  // loop closure
};

// Round the loop world's corridor on its centre line from robot1's spawn point, then 5 m on past the start (43 m).
std::vector<Eigen::Vector2d> ringPath() {
  return {{2.0, 0.75}, {13.25, 0.75}, {13.25, 7.25}, {0.75, 7.25}, {0.75, 0.75}, {7.0, 0.75}};
}

// A route file as scripted_drive_node runs it: the robot stands for its start_delay, then drives the route (a
// first frame taken while turning would draw the local map at the motion model's guess of the heading).
fm::sim::Route routeFile(const std::string& path) {
  const fm::YamlParamSource p = fm::YamlParamSource::fromFile(path);
  double delay = 0.0;
  p.get("start_delay", delay);
  std::vector<fm::sim::RouteSegment> segments = fm::sim::readRoute(p).segments();
  if (delay > 0.0) segments.insert(segments.begin(), fm::sim::RouteSegment{0.0, 0.0, delay});
  return fm::sim::Route(segments);
}

// The robot's waypoints in config/eval/willow_paths.yaml.
std::vector<Eigen::Vector2d> willowPath(const std::string& root, const std::string& robot) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : YAML::LoadFile(root + "/config/eval/willow_paths.yaml")[robot]) out.emplace_back(p[0].as<double>(), p[1].as<double>());
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string root = FM_SOURCE_DIR;
  std::string out, only;  // only: run the cases whose names start with it
  int seeds = 5;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--seeds") && i + 1 < argc) seeds = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--case") && i + 1 < argc) only = argv[++i];
    else out = argv[i];
  }
  try {
    const fm::sim::World world = fm::sim::loadWorldFile(root + "/config/worlds/office.yaml");
    const fm::sim::World loop_world = fm::sim::loadWorldFile(root + "/config/worlds/loop.yaml");
    const std::string willow_file = root + "/config/worlds/willow_offices.yaml";
    const bool have_willow = std::ifstream(root + "/../shared/data/maps/willow/navigation_stage_willow-full-0.05.pgm").good();
    const fm::sim::World willow_world = have_willow ? fm::sim::loadWorldFile(willow_file) : fm::sim::World{};
    fm::eval::MappingRunOptions o;
    o.urdf_xml = fm::readTextFile(root + "/urdf/tracked_robot.urdf");
    o.sim = fm::sim::readSimSettings(fm::YamlParamSource::fromFile(root + "/config/sim.yaml"));
    std::printf("seeds: %d count\n", seeds);
    std::map<std::string, CaseFigures> figures;
    for (const Case c : {Case{"office_raw", "robot1", "demo_route", true, false},
                         Case{"office_corrected", "robot1", "demo_route", true, true},
                         Case{"office_reference", "robot1", "demo_route", false, false},
                         Case{"office_turn_raw", "robot2", "demo_route_robot2", true, false},
                         Case{"office_turn_corrected", "robot2", "demo_route_robot2", true, true},
                         Case{"office_depth_odometry_only", "robot1", "demo_route", true, false, true},
                         Case{"office_depth_odometry_corrected", "robot1", "demo_route", true, true, true},
                         Case{"office_turn_depth_odometry_only", "robot2", "demo_route_robot2", true, false, true},
                         Case{"office_loop_closed", "robot1", "demo_route", true, true, false, true},
                         Case{"loop_raw", "robot1", "ring", true, false},
                         Case{"loop_corrected", "robot1", "ring", true, true},
                         Case{"loop_closed", "robot1", "ring", true, true, false, true},
                         Case{"loop_depth_odometry_only", "robot1", "ring", true, false, true},
                         Case{"loop_depth_odometry_closed", "robot1", "ring", true, false, true, true},
                         Case{"willow_robot1_depth_odometry_only", "robot1", "willow", true, false, true},
                         Case{"willow_robot1_depth_odometry_closed", "robot1", "willow", true, false, true, true},
                         Case{"willow_robot3_depth_odometry_only", "robot3", "willow", true, false, true},
                         Case{"willow_robot3_depth_odometry_closed", "robot3", "willow", true, false, true, true}}) {
      if (std::strncmp(c.name, only.c_str(), only.size()) != 0) continue;
      const bool willow = std::string(c.route) == "willow";
      if (willow && !have_willow) {
        std::printf("# SKIPPED %s: the willow_offices world needs ../shared/data/maps/willow beside the clone\n", c.name);
        continue;
      }
      fm::eval::MappingRunOptions run = o;
      run.robot = c.robot;
      const bool ring = std::string(c.route) == "ring";
      if (ring) run.waypoints = ringPath();
      else if (willow) run.waypoints = willowPath(root, c.robot), run.waypoint_time_limit = 1500.0;
      else run.route = routeFile(root + "/config/" + c.route + ".yaml");
      run.loop_closure = c.loops;
      if (!c.drift) run.sim.drift = fm::sim::OdometryDriftSettings{};
      run.matcher.enabled = c.correction;
      run.depth_odometry = c.depth;
      CaseFigures& f = figures[c.name];
      for (int seed = 1; seed <= seeds; ++seed) {
        run.sim.seed = seed;
        const fm::eval::MappingRunResult r = fm::eval::runMappingInSim(ring ? loop_world : willow ? willow_world : world, run);
        if ((ring || willow) && !r.reached_last_waypoint) std::fprintf(stderr, "%s seed %d: the drive did not reach its end\n", c.name, seed);
        f.loops.add(static_cast<double>(r.loops_closed));
        f.search_ms.add(r.loop_search_ms_max), f.optimise_ms.add(r.loop_optimise_ms_max), f.render_ms.add(r.loop_render_ms_max);
        const fm::OccupancyGridData map = r.mapper.occupancy();
        if (ring) {  // where the loop closes: the start of the ring, driven at the start and again at the end
          const fm::eval::WallError w = fm::eval::wallErrorIn(map, r.truth, {1.0, -0.2}, {7.5, 1.6});
          f.wall_mean.add(w.mean), f.wall_p95.add(w.p95);
        }
        f.precision.add(r.accuracy.precision), f.recall.add(r.accuracy.recall), f.iou.add(r.accuracy.iou);
        f.pose.add(r.final_position_error), f.yaw.add(r.final_yaw_error * 180.0 / M_PI);
        f.rotation.add(std::abs(fm::eval::mapRotationAgainst(map, r.truth)) * 180.0 / M_PI);
        f.ms.add(r.insert_ms_median), f.matches.add(static_cast<double>(r.matches));
        f.odometry_ms.add(r.odometry_ms_median);
        f.lost.add(r.odometry_states.count("lost") ? static_cast<double>(r.odometry_states.at("lost")) : 0.0);
        if (!out.empty() && seed == 1) savePicture(map, out + "/eval_" + c.name + ".png");
      }
      report(c.name, f);
      std::fflush(stdout);
    }
    const auto ran = [&](const char* a, const char* b) { return figures.count(a) && figures.count(b); };  // --case
    if (ran("office_corrected", "office_raw"))
      std::printf("office_corrected_over_raw_final_pose_error: %.3f ratio\n",
                  figures["office_corrected"].pose.mean() / std::max(1e-9, figures["office_raw"].pose.mean()));
    if (figures.count("loop_closed")) std::printf("large_loop_closed_iou: %.4f ratio\n", figures["loop_closed"].iou.mean());
    if (ran("office_turn_corrected", "office_turn_raw"))
      std::printf("office_turn_corrected_over_raw_map_rotation: %.3f ratio\n",
                  figures["office_turn_corrected"].rotation.mean() / std::max(1e-9, figures["office_turn_raw"].rotation.mean()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "eval_mapping: %s\n", e.what());
    return 1;
  }
  return 0;
}
