// replay_merging BAG [--config merger.yaml] [--reference ROBOT] [--rate HZ] [--verbose] [--truth ROBOT=X,Y,YAW ...]: the robots'
// maps recorded in a bag (/<robot>/map and /<robot>/map_updates; demo_fleet.launch record_maps:=true writes one) fed
// to the merging pipeline as map_merge_node feeds it (robot names as ids, one estimate every 1 / rate s of bag time),
// so a run's merges can be replayed under other settings. Prints each change of a robot's placement and, with
// --truth (its map frame in the reference robot's), how far off it is; then figures: per robot first_placed_s and
// final error, and wrong_placements (more than 0.5 m or 5 deg off the truth). --dump T BASE saves each robot's map
// as it was at T (map_server files BASE_<robot>).
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <map_msgs/OccupancyGridUpdate.h>
#include <nav_msgs/OccupancyGrid.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include "fleet_mapping/common/map_changes.h"
#include "fleet_mapping/common/map_file.h"
#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/merging/merge_params.h"
#include "fleet_mapping/merging/merging_pipeline.h"
#include "fleet_mapping/ros/conversions.h"

namespace fm = fleet_mapping;

namespace {

constexpr double kWrongMetres = 0.5, kWrongDegrees = 5.0;

struct Args {
  std::string bag, config, reference;
  double rate = 0.5;
  bool verbose = false;  // every estimate's reason for a robot not placed, not only changes
  double dump_at = -1.0;  // >= 0: each robot's map at the first estimate from then saved as <dump_base>_<robot>
  std::string dump_base = "replay";
  std::map<std::string, fm::Pose2D> truth;
};

struct Placement {
  bool placed = false;
  fm::Pose2D at;
  double first_placed = -1.0;
};

int usage(const char* why) {
  std::fprintf(stderr, "replay_merging: %s\nusage: replay_merging BAG [--config merger.yaml] [--reference ROBOT] "
               "[--rate HZ] [--verbose] [--dump T BASE] [--truth ROBOT=X,Y,YAW ...]\n", why);
  return 2;
}

bool parse(int argc, char** argv, Args& a) {
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    const bool has_value = k + 1 < argc;
    if (arg == "--config" && has_value) a.config = argv[++k];
    else if (arg == "--reference" && has_value) a.reference = argv[++k];
    else if (arg == "--rate" && has_value) a.rate = std::atof(argv[++k]);
    else if (arg == "--verbose") a.verbose = true;
    else if (arg == "--dump" && k + 2 < argc) a.dump_at = std::atof(argv[++k]), a.dump_base = argv[++k];
    else if (arg == "--truth" && has_value) {
      const std::string v = argv[++k];
      const size_t eq = v.find('=');
      fm::Pose2D p;
      if (eq == std::string::npos || std::sscanf(v.c_str() + eq + 1, "%lf,%lf,%lf", &p.x, &p.y, &p.yaw) != 3) return false;
      a.truth[v.substr(0, eq)] = p;
    } else if (!arg.empty() && arg[0] == '-') return false;
    else a.bag = arg;
  }
  return !a.bag.empty() && a.rate > 0.0;
}

// "/robot1/map" -> "robot1" (and the same for map_updates); "" for other topics.
std::string robotOf(const std::string& topic, bool& update) {
  const size_t slash = topic.find('/', 1);
  if (topic.empty() || topic[0] != '/' || slash == std::string::npos) return "";
  const std::string rest = topic.substr(slash);
  update = rest == "/map_updates";
  return update || rest == "/map" ? topic.substr(1, slash - 1) : "";
}

// Metres and degrees between a placement and the truth.
void errorOf(const fm::Pose2D& at, const fm::Pose2D& truth, double& metres, double& degrees) {
  metres = std::hypot(at.x - truth.x, at.y - truth.y);
  degrees = std::abs(std::remainder(at.yaw - truth.yaw, 2.0 * M_PI)) * 180.0 / M_PI;
}

class Replay {
 public:
  Replay(const Args& a, const fm::merging::MergeSettings& s) : a_(a), pipeline_(s) {}

  void add(const rosbag::MessageInstance& m) {
    bool update = false;
    const std::string robot = robotOf(m.getTopic(), update);
    if (robot.empty()) return;
    std::string why;
    if (!update) {
      const auto msg = m.instantiate<nav_msgs::OccupancyGrid>();
      if (msg && !fm::ros_conv::fromOccupancyGridMsg(*msg, grids_[robot], why)) grids_.erase(robot);
    } else if (grids_.count(robot)) {
      const auto msg = m.instantiate<map_msgs::OccupancyGridUpdate>();
      if (msg) fm::applyPatch(grids_[robot], fm::ros_conv::fromOccupancyGridUpdateMsg(*msg), why);
    }
    if (!why.empty()) std::fprintf(stderr, "replay_merging: %s at %.1f s: %s\n", m.getTopic().c_str(), m.getTime().toSec(), why.c_str());
  }

  void estimateAt(double t) {
    std::vector<std::string> names;
    std::vector<fm::OccupancyGridData> grids;
    for (const auto& [name, g] : grids_) names.push_back(name), grids.push_back(g);
    size_t ref = 0;
    if (!a_.reference.empty()) {
      while (ref < names.size() && names[ref] != a_.reference) ++ref;
      if (ref == names.size()) return;  // the reference robot has no map yet
    }
    if (a_.dump_at >= 0.0 && t >= a_.dump_at && !dumped_) {
      for (const auto& [name, g] : grids_) std::printf("%s_map_at_%.1f_s: %s\n", name.c_str(), t, fm::saveMapFile(g, a_.dump_base + "_" + name).c_str());
      dumped_ = true;
    }
    pipeline_.feed(grids, names);
    pipeline_.estimateTransforms(ref);
    for (size_t k = 0; k < names.size(); ++k) report(t, names[k], pipeline_.results()[k]);
  }

  int summary() const {
    int wrong = 0;
    for (const auto& [name, p] : placements_) {
      std::printf("%s_first_placed_s: %.1f s\n", name.c_str(), p.first_placed);
      const auto truth = a_.truth.find(name);
      if (truth == a_.truth.end() || !p.placed) continue;
      double m = 0.0, deg = 0.0;
      errorOf(p.at, truth->second, m, deg);
      std::printf("%s_final_error_m: %.3f m\n%s_final_error_deg: %.2f deg\n", name.c_str(), m, name.c_str(), deg);
    }
    for (const auto& [name, n] : wrong_) wrong += n;
    std::printf("wrong_placements: %d count\n", wrong);
    return 0;
  }

 private:
  void report(double t, const std::string& name, const fm::merging::GridResult& r) {
    Placement& p = placements_[name];
    const bool moved = r.merged && (!p.placed || std::hypot(r.global_T_grid.x - p.at.x, r.global_T_grid.y - p.at.y) > 0.05 ||
                                    std::abs(std::remainder(r.global_T_grid.yaw - p.at.yaw, 2.0 * M_PI)) > 0.01);
    if (!moved && r.merged == p.placed && !(a_.verbose && !r.merged)) return;
    p.placed = r.merged, p.at = r.global_T_grid;
    if (r.merged && p.first_placed < 0.0) p.first_placed = t;
    std::printf("%7.1f s %s: %s", t, name.c_str(), r.merged ? "placed" : "not placed");
    if (r.merged) std::printf(" at (%.3f m, %.3f m, %.2f deg)", p.at.x, p.at.y, p.at.yaw * 180.0 / M_PI);
    const auto truth = a_.truth.find(name);
    if (r.merged && truth != a_.truth.end()) {
      double m = 0.0, deg = 0.0;
      errorOf(p.at, truth->second, m, deg);
      const bool wrong = m > kWrongMetres || deg > kWrongDegrees;
      wrong_[name] += wrong;
      std::printf(", %.3f m / %.2f deg off the truth%s", m, deg, wrong ? ": WRONG" : "");
    }
    std::printf(": %s\n", r.reason.c_str());
  }

  const Args& a_;
  fm::merging::MergingPipeline pipeline_;
  std::map<std::string, fm::OccupancyGridData> grids_;
  std::map<std::string, Placement> placements_;
  std::map<std::string, int> wrong_;
  bool dumped_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (!parse(argc, argv, a)) return usage("bad arguments");
  try {
    const fm::merging::MergeSettings s = a.config.empty() ? fm::merging::MergeSettings{}
                                                          : fm::merging::readMergeSettings(fm::YamlParamSource::fromFile(a.config));
    rosbag::Bag bag(a.bag, rosbag::bagmode::Read);
    Replay replay(a, s);
    double next = -1.0;
    for (const rosbag::MessageInstance& m : rosbag::View(bag)) {
      const double t = m.getTime().toSec();
      if (next < 0.0) next = t + 1.0 / a.rate;
      for (; t >= next; next += 1.0 / a.rate) replay.estimateAt(next);
      replay.add(m);
    }
    return replay.summary();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "replay_merging: %s\n", e.what());
    return 1;
  }
}
