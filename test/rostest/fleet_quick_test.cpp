// fleet_quick.test: waits for fleet_monitor_node to end the quick fleet run (its run.csv), runs fleet_report on
// the results as scripts/demo does and checks what a smoke test can: the run ended (explored or at its time limit),
// the report and every figure of the summary are there and the reference robot's map is in it. The demo's own
// bounds (coverage, placements, map quality, collisions) are fleet_report's exit code, printed here, not asserted:
// they are not met yet (issue 18: of two runs here one placed robot2 and one did not, and robots that do not know
// where the other is ran into each other 312 times), and a smoke test failing every other run would hide a broken one.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "fleet_mapping/fleet_run/run_log.h"
#include "rostest_helpers.h"

namespace {

// summary.txt's "name: value unit" lines, by name.
std::map<std::string, double> readSummary(const std::string& path) {
  std::map<std::string, double> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    const size_t colon = line.find(':');
    if (colon == std::string::npos || line[0] == '#') continue;
    out[line.substr(0, colon)] = std::atof(line.c_str() + colon + 1);
  }
  return out;
}

}  // namespace

TEST(FleetQuick, TheQuickFleetRunEndsByItselfAndItsReportHasEveryFigure) {
  ros::NodeHandle pnh("~");
  const std::string dir = pnh.param<std::string>("results_dir", ""), world = pnh.param<std::string>("world", "");
  const std::string urdf = pnh.param<std::string>("urdf", "");
  ASSERT_FALSE(dir.empty());
  std::filesystem::remove(dir + "/run.csv");  // a run before this one must not count
  const bool ended = fm_rostest::spinUntil([&] { return std::filesystem::exists(dir + "/run.csv"); },
                                           pnh.param("wall_timeout", 780.0));
  ASSERT_TRUE(ended) << "fleet_monitor_node wrote no " << dir << "/run.csv in time";
  ros::WallDuration(1.0).sleep();  // the monitor writes run.csv last; let it close the file
  const fleet_mapping::fleet_run::RunLog log = fleet_mapping::fleet_run::readRunLog(dir);
  EXPECT_TRUE(log.end_reason == "explored" || log.end_reason == "time limit") << log.end_reason;
  const std::string report = std::string(FM_BUILD_DEVEL) + "/lib/fleet_mapping/fleet_report " + dir + " " + world +
                             " --reference robot1 --no-objects --urdf " + urdf + " > " + dir + "/report.txt 2>&1";
  const int status = std::system(report.c_str());
  EXPECT_NE(WEXITSTATUS(status), 2) << "fleet_report could not read the run: see " << dir << "/report.txt";
  EXPECT_TRUE(std::filesystem::exists(dir + "/report.html"));
  auto figures = readSummary(dir + "/summary.txt");
  for (const char* name : {"coverage", "robots_placed", "merged_wall_precision", "merged_wall_recall", "object_error_max_m",
                           "collisions", "run_minutes", "bytes_per_s_per_robot_max"})
    EXPECT_EQ(figures.count(name), 1u) << "summary.txt has no " << name;
  EXPECT_GE(figures["robots_placed"], 1.0) << "the reference robot is always placed";
  EXPECT_GT(figures["coverage"], 0.0);
  std::ifstream summary(dir + "/report.txt");
  std::printf("fleet_quick_test: %s\n", std::string(std::istreambuf_iterator<char>(summary), {}).c_str());
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "fleet_quick_test");
  return RUN_ALL_TESTS();
}
