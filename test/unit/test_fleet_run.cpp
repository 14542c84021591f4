// The demo's run log and its scoring: the log reads back what was written, a bad file is refused by name, and the
// merged map is scored against the world in the right frame (a true map passes, a shifted one does not).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "fleet_mapping/common/stage_stats.h"
#include "fleet_mapping/fleet_run/node_load.h"
#include "fleet_mapping/fleet_run/stage_log.h"
#include "fleet_mapping/fleet_run/run_figures.h"
#include "fleet_mapping/sim/world_loader.h"

namespace fr = fleet_mapping::fleet_run;
namespace fs = fleet_mapping::sim;
using fleet_mapping::OccupancyGridData;
using fleet_mapping::Pose2D;

namespace {

// A 4 m x 3 m room with a pillar; robot1 spawned at (1, 1) facing +y, a bin at (3, 2).
const char* kWorld = R"(
name: room
walls:
  - {from: [0, 0], to: [4, 0]}
  - {from: [4, 0], to: [4, 3]}
  - {from: [4, 3], to: [0, 3]}
  - {from: [0, 3], to: [0, 0]}
boxes:
  - {name: pillar, center: [2.0, 1.5], size: [0.3, 0.3, 1.0]}
objects:
  - {name: bin, shape: cylinder, center: [3, 2], radius: 0.15, height: 0.4}
robots:
  - {name: robot1, pose: [1.0, 1.0, 1.5707963]}
)";

std::string tempDir(const std::string& name) {
  const std::string d = (std::filesystem::temp_directory_path() / ("fm_fleet_run_" + name)).string();
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

fr::RunLog someLog() {
  fr::RunLog log;
  log.coverage = {{1.0, 2.5, 0.25}, {2.0, 9.0, 0.9}};
  log.poses = {{1.0, "robot1", 1.0, 1.0, 1.57}, {2.0, "robot1", 1.5, 1.2, 1.0}};
  log.placements = {{0.5, "robot1", true, 0.0}, {1.5, "robot2", true, 0.83}, {1.8, "robot2", false, 0.83}};
  log.robots["robot1"] = {"explored", 0, 1, 5000.0, 120.0, true, 0.0, 0.0, 0.0};  // the reference: at identity
  log.robots["robot2"] = {"alone: exploring, its map", 2, 0, 7000.0, 80.0};
  log.stages[{"/robot1/mapper", "insert"}] = {40, 2.5, 9.0};
  log.stages[{"/map_merge", "estimate"}] = {3, 120.0, 300.0};
  log.duration = 2.0, log.wall_minutes = 0.1, log.end_reason = "explored";
  return log;
}

// The world's map as the merger would publish it, in robot1's map frame (its spawn pose), 2 cm cells.
OccupancyGridData mergedInRobot1Frame(const fs::World& w, double shift_x) {
  OccupancyGridData g;
  g.resolution = 0.02, g.width = 300, g.height = 300, g.origin = {-2.5, -3.5};
  g.data.assign(g.cells(), -1);
  const Pose2D spawn = w.robots.front().pose;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const Eigen::Vector2d c = g.centreOf({x, y});
      const double cs = std::cos(spawn.yaw), sn = std::sin(spawn.yaw);
      const double wx = spawn.x + cs * c.x() - sn * c.y() - shift_x, wy = spawn.y + sn * c.x() + cs * c.y();
      if (wx < -0.02 || wy < -0.02 || wx > 4.02 || wy > 3.02) continue;
      const bool pillar = std::abs(wx - 2.0) <= 0.15 && std::abs(wy - 1.5) <= 0.15;
      const bool bin = std::hypot(wx - 3.0, wy - 2.0) <= 0.15;
      const bool wall = wx < 0.02 || wy < 0.02 || wx > 3.98 || wy > 2.98 || pillar || bin;
      g.data[static_cast<size_t>(y) * g.width + x] = wall ? 100 : 0;
    }
  return g;
}

const fr::RunLog& someLog_ref() {
  static const fr::RunLog log = someLog();
  return log;
}

fr::RunFigures score(const fs::World& w, const fr::RunLog& log, double shift_x) {
  fr::RunInputs in;
  in.world = &w, in.log = &log;
  in.merged = mergedInRobot1Frame(w, shift_x);
  in.world_T_merged = w.robots.front().pose;
  in.robot_maps["robot1"] = in.merged;
  fleet_mapping::mapping::MapObject bin;
  bin.name = "bin";
  bin.position = {1.0 - 0.05, -2.0, 0.0};  // robot1's frame: 1 m ahead (+y world), 2 m to its right (+x world)
  in.robot_objects = {{"robot1", {bin}}};
  return fr::scoreRun(in, fr::ScoringSettings{});
}

}  // namespace

TEST(RunLog, ReadsBackWhatItWrote) {
  const std::string dir = tempDir("roundtrip");
  const fr::RunLog a = someLog();
  fr::writeRunLog(a, dir);
  const fr::RunLog b = fr::readRunLog(dir);
  ASSERT_EQ(b.coverage.size(), 2u);
  EXPECT_DOUBLE_EQ(b.coverage[1].coverage, 0.9);
  ASSERT_EQ(b.poses.size(), 2u);
  EXPECT_EQ(b.poses[1].robot, "robot1");
  EXPECT_DOUBLE_EQ(b.poses[1].x, 1.5);
  ASSERT_EQ(b.placements.size(), 3u);
  EXPECT_DOUBLE_EQ(b.placements[1].confidence, 0.83);
  EXPECT_EQ(b.robots.at("robot2").state, "alone: exploring; its map");  // a comma would break the row
  EXPECT_EQ(b.robots.at("robot2").collisions, 2u);
  EXPECT_DOUBLE_EQ(b.robots.at("robot1").bytes_sent, 5000.0);
  EXPECT_TRUE(b.robots.at("robot1").placed);
  EXPECT_FALSE(b.robots.at("robot2").placed);
  EXPECT_EQ(b.end_reason, "explored");
  EXPECT_TRUE(fr::placedAtEnd(b, "robot1"));
  EXPECT_FALSE(fr::placedAtEnd(b, "robot2"));  // placed, then dropped
  EXPECT_FALSE(fr::placedAtEnd(b, "robot3"));
  ASSERT_EQ(b.stages.size(), 2u);
  const fr::StageTiming& insert = b.stages.at({"/robot1/mapper", "insert"});
  EXPECT_EQ(insert.count, 40u);
  EXPECT_DOUBLE_EQ(insert.median_ms, 2.5);
  EXPECT_DOUBLE_EQ(insert.max_ms, 9.0);
  std::filesystem::remove(dir + "/stages.csv");  // a run logged before stage timings still reads
  EXPECT_TRUE(fr::readRunLog(dir).stages.empty());
}

TEST(RunLog, ABadFileIsRefusedByNameAndLine) {
  const std::string dir = tempDir("bad");
  fr::writeRunLog(someLog(), dir);
  std::ofstream(dir + "/coverage.csv") << "t,known_free_m2,coverage\n1,2,0.5\n2,x,0.6\n";
  try {
    fr::readRunLog(dir);
    FAIL() << "a non-number was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("coverage.csv line 3"), std::string::npos) << e.what();
  }
  std::filesystem::remove(dir + "/placements.csv");
  EXPECT_THROW(fr::readRunLog(dir), std::runtime_error);
}

TEST(RunLog, TheProgressLineSaysCoveragePlacementsAndStates) {
  const std::string line = fr::progressLine(someLog(), 120.0);
  EXPECT_NE(line.find("coverage  90 %"), std::string::npos) << line;
  EXPECT_NE(line.find("placed 1/2"), std::string::npos) << line;
  EXPECT_NE(line.find("robot1 explored"), std::string::npos) << line;
  EXPECT_NE(line.find("collisions 2"), std::string::npos) << line;
}

TEST(RunFigures, TheTrueMapInTheReferenceRobotsFramePasses) {
  const fs::World w = fs::parseWorld(kWorld, "room", ".");
  const fr::RunLog log = someLog();
  const fr::RunFigures f = score(w, log, 0.0);
  EXPECT_GT(f.merged_wall_precision, 0.97);
  EXPECT_GT(f.merged_wall_recall, 0.97);
  EXPECT_GT(f.coverage, 0.97);
  ASSERT_EQ(f.objects.size(), 1u);
  EXPECT_NEAR(f.objects[0].x, 3.0, 1e-6);
  EXPECT_NEAR(f.objects[0].y, 1.95, 1e-6);
  EXPECT_NEAR(f.object_error_max_m, 0.05, 1e-6);
  EXPECT_EQ(f.robots, 2u);
  EXPECT_EQ(f.robots_placed, 1u);
  EXPECT_EQ(f.collisions, 2u);
  EXPECT_DOUBLE_EQ(f.bytes_per_s_per_robot_max, 7080.0);
  ASSERT_EQ(f.robot_figures.size(), 2u);
  EXPECT_GT(f.robot_figures[0].own_precision, 0.97);  // robot1's own map laid at its spawn pose
  EXPECT_NEAR(f.robot_figures[0].placement_error_m, 0.0, 1e-9);
  EXPECT_FALSE(f.robot_figures[1].placed);
  fr::Bounds b;
  bool placed_failed = false;
  for (const fr::Check& c : fr::checkRun(f, b)) {
    if (c.name == "robots placed") placed_failed = !c.pass;
    if (c.name == "merged wall precision" || c.name == "merged wall recall" || c.name == "object error max") {
      EXPECT_TRUE(c.pass) << c.name;
    }
  }
  EXPECT_TRUE(placed_failed);  // robot2 was dropped
}

TEST(RunFigures, AMapHalfAMetreOffFailsPrecisionAndRecall) {
  const fs::World w = fs::parseWorld(kWorld, "room", ".");
  const fr::RunFigures f = score(w, someLog(), 0.5);  // beyond the 0.3 m alignment window: 0.2 m stays off
  EXPECT_LT(f.merged_wall_precision, 0.85);
  EXPECT_LT(f.merged_wall_recall, 0.85);
}

// The tolerance is inclusive: walls exactly 10 cm (two 5 cm cells) off are right (in float metres 2 x 0.05 was
// above 0.10 and they all counted as wrong: a true map scored 0.75-0.95 in the demo).
TEST(RunFigures, WallsExactlyTheToleranceOffCountAsRight) {
  const fs::World w = fs::parseWorld(kWorld, "room", ".");
  const fr::RunFigures f = score(w, someLog(), 0.10);
  EXPECT_GE(f.merged_wall_precision, 0.95);
  EXPECT_GE(f.merged_wall_recall, 0.95);
}

// A map's frame is arbitrary: walls 0.2 m off where the map was given (beyond the 10 cm tolerance) are scored where
// they fit, within the 0.3 m window, and the summary says how far that moved them; 0.5 m off stays wrong (above).
TEST(RunFigures, AMapIsScoredWhereItsWallsFitWithinTheWindow) {
  const fs::World w = fs::parseWorld(kWorld, "room", ".");
  const fr::RunFigures f = score(w, someLog(), 0.2);
  EXPECT_GE(f.merged_wall_precision, 0.95);
  EXPECT_GE(f.merged_wall_recall, 0.95);
  EXPECT_LT(f.merged_alignment.precision_as_given, 0.8);
  EXPECT_NEAR(std::hypot(f.merged_alignment.offset.x, f.merged_alignment.offset.y), 0.2, 0.03);
  const std::string summary = fr::summaryText(f);
  const size_t at = summary.find("merged_alignment_m: ");
  ASSERT_NE(at, std::string::npos) << summary;
  EXPECT_NEAR(std::atof(summary.c_str() + at + 20), 0.2, 0.03) << summary;
  fr::ScoringSettings as_given;
  as_given.align_window = 0.0, as_given.align_window_deg = 0.0;
  fr::RunInputs in;
  in.world = &w, in.log = &someLog_ref();
  in.merged = mergedInRobot1Frame(w, 0.2);
  in.world_T_merged = w.robots.front().pose;
  EXPECT_LT(fr::scoreRun(in, as_given).merged_wall_precision, 0.8);
}

TEST(RunFigures, TheSummaryUsesTheFigureNames) {
  const fs::World w = fs::parseWorld(kWorld, "room", ".");
  const std::string s = fr::summaryText(score(w, someLog(), 0.0));
  for (const char* name : {"coverage: ", "robots_placed: ", "merged_wall_precision: ", "merged_wall_recall: ",
                           "object_error_max_m: ", "collisions: ", "run_minutes: ", "bytes_per_s_per_robot_max: "})
    EXPECT_NE(s.find(name), std::string::npos) << name;
}

TEST(NodeLoad, RosNodesAreReadFromProcByNameAndNamespace) {
  const std::string proc = tempDir("proc");
  auto write = [&](const std::string& pid, const std::string& file, const std::string& text) {
    std::filesystem::create_directories(proc + "/" + pid);
    std::ofstream(proc + "/" + pid + "/" + file, std::ios::binary) << text;
  };
  const long tick = sysconf(_SC_CLK_TCK), page = sysconf(_SC_PAGESIZE);
  auto nul = [](std::initializer_list<std::string> parts) {  // as /proc keeps them: each string ends in a NUL
    std::string s;
    for (const auto& p : parts) s += p + '\0';
    return s;
  };
  write("123", "cmdline", nul({"/opt/mapper_node", "__name:=mapper", "__log:=/tmp/x.log"}));
  write("123", "environ", nul({"HOME=/root", "ROS_NAMESPACE=/robot1"}));
  // the command in parentheses may hold spaces and ')': fields are counted after the last ')'
  write("123", "stat", "123 (mapper (a) b) S 1 1 1 0 -1 0 0 0 0 0 " + std::to_string(3 * tick) + " " + std::to_string(tick) + " 0 0\n");
  write("123", "statm", "1000 512 100 1 0 200 0\n");
  write("456", "cmdline", nul({"/bin/bash", "-c"}));  // no ROS node
  write("456", "stat", "456 (bash) S 1 1 1 0 -1 0 0 0 0 0 1 1 0 0\n");
  write("456", "statm", "10 5 1 1 0 2 0\n");
  const auto r = fr::readRosProcesses(proc);
  ASSERT_EQ(r.size(), 1u);
  ASSERT_TRUE(r.count("/robot1/mapper"));
  EXPECT_NEAR(r.at("/robot1/mapper").cpu_seconds, 4.0, 1e-9);
  EXPECT_NEAR(r.at("/robot1/mapper").rss_mb, 512.0 * page / (1024.0 * 1024.0), 1e-9);
}

// A node's period summary: median, largest and count per stage; NaN and negative times are not times.
TEST(StageStats, EachPeriodSummarisesItsOwnSamplesOnly) {
  fleet_mapping::StageStats s;
  for (double ms : {3.0, 1.0, 2.0, 10.0, 2.5}) s.add("insert", ms);
  s.add("insert", std::nan("")), s.add("insert", -1.0);
  auto period = s.take();
  ASSERT_EQ(period.size(), 1u);
  EXPECT_EQ(period.at("insert").count, 5u);
  EXPECT_DOUBLE_EQ(period.at("insert").median_ms, 2.5);
  EXPECT_DOUBLE_EQ(period.at("insert").max_ms, 10.0);
  s.add("plan", 4.0);
  period = s.take();
  EXPECT_EQ(period.count("insert"), 0u);
  EXPECT_EQ(period.at("plan").count, 1u);
}

// Over a run the periods' medians are weighted by their samples: one slow period of few samples moves the max, not the median.
TEST(StageRecorder, TheRunsMedianWeighsEachPeriodByItsSamples) {
  fr::StageRecorder r;
  r.add("/robot1/mapper", "insert", {2.0, 4.0, 100});
  r.add("/robot1/mapper", "insert", {50.0, 80.0, 5});  // two slow periods of few samples: the median of the
  r.add("/robot1/mapper", "insert", {60.0, 70.0, 5});  // periods' medians would be 50 ms
  r.add("/robot1/mapper", "insert", {1.0, 1.0, 0});    // an empty period is no evidence
  const auto t = r.timings();
  const fr::StageTiming& insert = t.at({"/robot1/mapper", "insert"});
  EXPECT_EQ(insert.count, 110u);
  EXPECT_DOUBLE_EQ(insert.median_ms, 2.0);
  EXPECT_DOUBLE_EQ(insert.max_ms, 80.0);
}

TEST(NodeLoad, CpuIsTheShareOfOneCoreOverTheTimeWatched) {
  fr::NodeLoadRecorder rec;
  rec.add(0.0, {{"/a", {10.0, 50.0}}});
  rec.add(10.0, {{"/a", {15.0, 80.0}}, {"/b", {1.0, 5.0}}});
  rec.add(20.0, {{"/a", {20.0, 60.0}}, {"/b", {1.0, 5.0}}});
  const auto l = rec.loads();
  EXPECT_NEAR(l.at("/a").cpu_percent, 50.0, 1e-9);
  EXPECT_NEAR(l.at("/a").rss_max_mb, 80.0, 1e-9);
  EXPECT_NEAR(l.at("/b").cpu_percent, 0.0, 1e-9);
}
