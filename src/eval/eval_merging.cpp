// Map merging on real data (no arguments): the real pairs of ../shared/data/maps merged or refused, and
// overlapping crops of real maps, rotated 0..180 deg, at 35 % and 20 % overlap, scored against the truth.
// One line per case, then the totals as "name: value unit".
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <fstream>

#include "fleet_mapping/common/map_file.h"
#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/common/text_file.h"
#include "fleet_mapping/eval/mapping_run.h"
#include "fleet_mapping/eval/merge_cases.h"
#include "fleet_mapping/merging/merging_pipeline.h"
#include "fleet_mapping/sim/sim_params.h"
#include "fleet_mapping/sim/world_loader.h"

namespace fm = fleet_mapping;

namespace {

constexpr double kDeg = M_PI / 180.0;

struct Outcome {
  bool merged = false;
  fm::Pose2D a_T_b;
  double seconds = 0.0;
  std::string reason;
  double confidence = 0.0, conflict = 0.0;
};

// An estimate against a case's truth: on target within 0.5 deg and 2 cells; a merge beyond 1 deg or 5 cells is wrong.
struct Judgement {
  double rotation_deg = 0.0, cells = 0.0;
  bool on_target = false, wrong = false;
};

Judgement judge(const fm::eval::MergeCase& c, const Outcome& o) {
  double rot = 0.0, trans = 0.0;
  fm::eval::poseError(c, o.a_T_b, rot, trans);
  Judgement j;
  j.rotation_deg = rot / kDeg, j.cells = trans / c.a.resolution;
  j.on_target = o.merged && j.rotation_deg <= 0.5 && j.cells <= 2.0;
  j.wrong = o.merged && (j.rotation_deg > 1.0 || j.cells > 5.0);
  return j;
}

fm::merging::MergeSettings g_settings;  // defaults; --confidence C, --estimate-scale F to explore

Outcome merge(const fm::eval::MergeCase& c) {
  fm::merging::MergingPipeline p{g_settings};
  const auto t0 = std::chrono::steady_clock::now();
  p.feed({c.a, c.b});
  Outcome o;
  o.merged = p.estimateTransforms(0);
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  o.a_T_b = p.pairs().empty() ? p.results()[1].global_T_grid : p.pairs()[0].i_T_j;  // refused: what was refused
  o.reason = p.pairs().empty() ? p.results()[1].reason : p.pairs()[0].estimate.reason;
  o.confidence = p.pairs().empty() ? 0.0 : p.pairs()[0].estimate.confidence;
  o.conflict = p.pairs().empty() ? 0.0 : p.pairs()[0].estimate.conflict;
  return o;
}

struct Source {
  std::string name;
  fm::OccupancyGridData grid;
};

std::vector<Source> sources(const std::string& dir) {
  std::vector<Source> out;
  auto add = [&](const std::string& name, const std::string& path, double res) {
    if (!std::ifstream(dir + path).good()) return;
    const bool yaml = path.size() > 5 && path.substr(path.size() - 5) == ".yaml";
    out.push_back({name, yaml ? fm::loadMapFile(dir + path) : fm::eval::loadImageMap(dir + path, res)});
  };
  add("willow", "willow/navigation_stage_willow-full-0.05.pgm", 0.05);
  add("level5", "level5/level5_hokuyo.jpg", 0.05);
  add("olin", "olin_ac109/ac109_1.yaml", 0.02);
  add("levine", "upenn_levine/levinelobby.yaml", 0.05);
  add("intel", "radish_crops/intel_oregon_crop_2.jpg", 0.05);
  return out;
}

// The demo's two maps without ROS: robot1 along config/demo_route.yaml with the drift of config/sim.yaml (its mapper
// correcting it), robot2 turning on the spot (config/demo_route_robot2.yaml), each map in its own start frame as on
// the robots; the truth is the simulator's spawn poses.
fm::eval::MergeCase simDemoCase() {
  const std::string root = FM_SOURCE_DIR;
  const fm::sim::World world = fm::sim::loadWorldFile(root + "/config/worlds/office.yaml");
  fm::eval::MappingRunOptions o;
  o.urdf_xml = fm::readTextFile(root + "/urdf/tracked_robot.urdf");
  o.sim = fm::sim::readSimSettings(fm::YamlParamSource::fromFile(root + "/config/sim.yaml"));
  auto mapOf = [&](const std::string& robot, const std::string& route) {
    o.robot = robot, o.route = fm::sim::readRoute(fm::YamlParamSource::fromFile(root + "/config/" + route));
    return fm::eval::regridded(fm::eval::runMappingInSim(world, o).mapper.occupancy(), world.findRobot(robot)->pose);
  };
  const fm::Pose2D s1 = world.findRobot("robot1")->pose, s2 = world.findRobot("robot2")->pose;
  return {"sim_demo robot1 + robot2", mapOf("robot1", "demo_route.yaml"), mapOf("robot2", "demo_route_robot2.yaml"), true,
          fm::compose(fm::inverse(s1), s2)};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--confidence") g_settings.confidence_threshold = std::atof(argv[2]);
  if (argc == 3 && std::string(argv[1]) == "--estimate-scale") g_settings.max_scale_estimate = std::atof(argv[2]);
  const std::string dir = std::string(FM_SOURCE_DIR) + "/../shared/data/maps/";
  const auto real = fm::eval::realPairs(dir);
  if (real.empty()) {
    std::printf("skipped: no maps under %s\n", dir.c_str());
    return 0;
  }
  int real_merged = 0, real_on_target = 0, real_truths = 0, wrong = 0;
  {  // the demo's maps: 5 cm and 1 deg is the goal (issue 15)
    const fm::eval::MergeCase c = simDemoCase();
    const Outcome o = merge(c);
    double rot = 0.0, trans = 0.0;
    fm::eval::poseError(c, o.a_T_b, rot, trans);
    const bool wrong_here = o.merged && (rot > 1.0 * kDeg || trans > 0.25);
    wrong += wrong_here;
    std::printf("# sim %s: %s, off the truth by %.2f deg, %.3f m, %.3f s: %s\n", c.name.c_str(),
                o.merged ? (wrong_here ? "MERGED WRONG" : "merged") : "refused", rot / kDeg, trans, o.seconds, o.reason.c_str());
    std::printf("sim_demo_within_5cm_1deg: %d bool\n", o.merged && rot <= 1.0 * kDeg && trans <= 0.05);
  }
  for (const auto& c : real) {
    const Outcome o = merge(c);
    real_merged += o.merged;
    std::string truth = "no truth";
    if (c.has_truth) {  // crops of one image: the offset of identical pixels
      const Judgement j = judge(c, o);
      ++real_truths, real_on_target += j.on_target, wrong += j.wrong;
      char buf[96];
      std::snprintf(buf, sizeof buf, "%s off the truth by %.2f deg, %.1f cells", j.wrong ? "WRONG:" : "estimate",
                    j.rotation_deg, j.cells);
      truth = buf;
    }
    std::printf("# real %-34s %-7s yaw %7.2f deg, t (%7.2f, %7.2f) m, %s, confidence %.2f, conflict %.2f, %.3f s: %s\n",
                c.name.c_str(), o.merged ? "merged" : "refused", o.a_T_b.yaw / kDeg, o.a_T_b.x, o.a_T_b.y, truth.c_str(),
                o.confidence, o.conflict, o.seconds, o.reason.c_str());
  }
  for (const double overlap : {0.35, 0.20}) {
    int cases = 0, merged = 0, on_target = 0;
    for (const auto& src : sources(dir))
      for (int deg = 0; deg <= 180; deg += 30) {
        const auto c = fm::eval::cropCase(src.name, src.grid, overlap, deg * kDeg);
        const Outcome o = merge(c);
        const Judgement j = judge(c, o);
        ++cases, merged += o.merged, on_target += j.on_target, wrong += j.wrong;
        std::printf("# crop %-7s overlap %2.0f %% rot %3d deg: %-7s rotation error %6.3f deg, translation error %6.2f cells, "
                    "confidence %.2f, conflict %.2f, %.3f s%s%s\n", src.name.c_str(), 100 * overlap, deg,
                    o.merged ? "merged" : "refused", j.rotation_deg, j.cells, o.confidence, o.conflict, o.seconds,
                    j.wrong ? " WRONG" : "", o.merged ? "" : (": " + o.reason).c_str());
      }
    const int pct = static_cast<int>(std::lround(100 * overlap));
    std::printf("crops_%d_merged: %d of %d count\n", pct, merged, cases);
    std::printf("crops_%d_within_0.5deg_2cells: %d of %d count\n", pct, on_target, cases);
  }
  // Negatives: crops of one map with a gap between them, and maps of different buildings: any merge is wrong.
  int negatives = 0, negative_merges = 0;
  const auto src = sources(dir);
  for (size_t k = 0; k < src.size(); ++k) {
    for (const int deg : {0, 90}) {
      const auto c = fm::eval::cropCase(src[k].name + "_gap", src[k].grid, -0.2, deg * kDeg);
      const Outcome o = merge(c);
      ++negatives, negative_merges += o.merged;
      std::printf("# negative %-12s rot %3d: %s (confidence %.2f, conflict %.2f): %s\n", c.name.c_str(), deg,
                  o.merged ? "MERGED (wrong)" : "refused", o.confidence, o.conflict, o.reason.c_str());
    }
    for (size_t m = k + 1; m < src.size(); ++m) {
      const Outcome o = merge({src[k].name + "+" + src[m].name, src[k].grid, src[m].grid, false, {}});
      ++negatives, negative_merges += o.merged;
      std::printf("# negative %s + %s: %s (confidence %.2f, conflict %.2f): %s\n", src[k].name.c_str(), src[m].name.c_str(),
                  o.merged ? "MERGED (wrong)" : "refused", o.confidence, o.conflict, o.reason.c_str());
    }
  }
  wrong += negative_merges;
  std::printf("negatives_refused: %d of %d count\n", negatives - negative_merges, negatives);
  std::printf("real_pairs_merged: %d of %zu count\n", real_merged, real.size());
  std::printf("real_pairs_within_0.5deg_2cells: %d of %d count (the pairs with a truth)\n", real_on_target, real_truths);
  std::printf("wrong_merges: %d count\n", wrong);
  return 0;
}
