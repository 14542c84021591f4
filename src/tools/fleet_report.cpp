// fleet_report RESULTS_DIR WORLD.yaml [--reference ROBOT|world] [--urdf ROBOT.urdf] [--no-objects] [--note TEXT]...
// Scores a fleet run (what fleet_monitor_node wrote in RESULTS_DIR: the run's CSVs, merged_map.yaml, each
// <robot>_map.yaml and its objects) against the world, writes RESULTS_DIR/report.html with its pictures and
// RESULTS_DIR/summary.txt, and prints the summary and its checks. The merged map's frame is the reference robot's
// map frame (its spawn pose in the world; the merger's reference_robot), or the world's (known poses). With --urdf
// only the free area a robot of that footprint can drive over counts for coverage and recall.
// Exit 0 when every check passes, 1 when one fails, 2 when the run cannot be read.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "fleet_mapping/common/map_file.h"
#include "fleet_mapping/common/text_file.h"
#include "fleet_mapping/fleet_run/report.h"
#include "fleet_mapping/mapping/map_objects_file.h"
#include "fleet_mapping/robot/robot_model.h"
#include "fleet_mapping/sim/world_loader.h"

namespace fm = fleet_mapping;

namespace {

struct Options {
  std::string dir, world, reference, urdf;
  bool objects = true;
  std::vector<std::string> notes;
};

Options parse(int argc, char** argv) {
  if (argc < 3) throw std::invalid_argument("usage: fleet_report RESULTS_DIR WORLD.yaml [--reference ROBOT|world] [--urdf ROBOT.urdf] [--no-objects] [--note TEXT]");
  Options o{argv[1], argv[2]};
  for (int i = 3; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--reference") && i + 1 < argc) o.reference = argv[++i];
    else if (!std::strcmp(argv[i], "--urdf") && i + 1 < argc) o.urdf = argv[++i];
    else if (!std::strcmp(argv[i], "--no-objects")) o.objects = false;
    else if (!std::strcmp(argv[i], "--note") && i + 1 < argc) o.notes.push_back(argv[++i]);
    else throw std::invalid_argument(std::string("unknown option ") + argv[i]);
  }
  return o;
}

fm::Pose2D mergedFrame(const fm::sim::World& world, const fm::fleet_run::RunLog& log, const std::string& reference) {
  if (reference == "world") return {};
  const std::string name = reference.empty() ? (log.robots.empty() ? "" : log.robots.begin()->first) : reference;
  const fm::sim::RobotSpawn* spawn = world.findRobot(name);
  if (!spawn) throw std::runtime_error("the reference robot '" + name + "' is not in the world file");
  return spawn->pose;
}

// Each robot's saved map and objects; a robot whose map is missing is said and left out.
void readRobots(const Options& o, const fm::fleet_run::RunLog& log, fm::fleet_run::RunInputs& run, fm::fleet_run::ReportInputs& rep) {
  for (const auto& [robot, r] : log.robots) {
    const std::string base = o.dir + "/" + robot + "_map";
    try {
      run.robot_maps[robot] = fm::loadMapFile(base + ".yaml");
      if (std::ifstream(fm::mapping::mapObjectsPath(base))) run.robot_objects.push_back({robot, fm::mapping::loadMapObjects(fm::mapping::mapObjectsPath(base))});
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fleet_report: %s's map: %s\n", robot.c_str(), e.what());
      rep.notes.push_back(robot + "'s map could not be read: " + e.what());
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    const fm::sim::World world = fm::sim::loadWorldFile(o.world);
    const fm::fleet_run::RunLog log = fm::fleet_run::readRunLog(o.dir);
    fm::fleet_run::RunInputs run;
    run.world = &world, run.log = &log;
    run.world_T_merged = mergedFrame(world, log, o.reference);
    fm::fleet_run::ReportInputs rep;
    rep.notes = o.notes;
    try {
      run.merged = fm::loadMapFile(o.dir + "/merged_map.yaml");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fleet_report: the merged map: %s\n", e.what());
    }
    readRobots(o, log, run, rep);
    fm::fleet_run::ScoringSettings scoring;
    if (!o.urdf.empty()) scoring.robot_radius = fm::robot::parseRobotModel(fm::readTextFile(o.urdf)).footprintRadius();
    const fm::fleet_run::RunFigures f = fm::fleet_run::scoreRun(run, scoring);
    fm::fleet_run::Bounds bounds;
    bounds.objects_expected = o.objects;
    rep.run = &run, rep.figures = &f, rep.checks = fm::fleet_run::checkRun(f, bounds);
    fm::fleet_run::writeReport(rep, o.dir);
    const std::string summary = fm::fleet_run::summaryText(f);
    std::ofstream(o.dir + "/summary.txt") << summary;
    std::fputs(summary.c_str(), stdout);
    for (const auto& r : f.robot_figures)
      std::printf("# %s: own map precision %.3f recall %.3f (aligned by %.3f m, %.2f deg; as given %.3f); placement %s\n",
                  r.robot.c_str(), r.own_precision, r.own_recall, std::hypot(r.own_alignment.offset.x, r.own_alignment.offset.y),
                  r.own_alignment.offset.yaw * 180.0 / M_PI, r.own_alignment.precision_as_given,
                  r.placed ? (std::to_string(r.placement_error_m).substr(0, 5) + " m, " + std::to_string(r.placement_error_deg).substr(0, 4) + " deg off").c_str() : "none");
    bool all = true;
    for (const auto& c : rep.checks) {
      std::printf("%s %s: %s (%s)\n", c.pass ? "pass" : "FAIL", c.name.c_str(), c.value.c_str(), c.bound.c_str());
      all = all && c.pass;
    }
    std::printf("report: %s/report.html\n", o.dir.c_str());
    return all ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fleet_report: %s\n", e.what());
    return 2;
  }
}
