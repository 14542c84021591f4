// exploration_sim.launch with nobody clicking: two robots with known initial poses explore the office by
// themselves until the merged /map knows ~coverage of the free area they can reach (ground truth from the world).
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>

#include <cstdio>

#include "fleet_mapping/ExplorationStatus.h"
#include "fleet_mapping/eval/exploration_run.h"
#include "fleet_mapping/eval/mapping_run.h"
#include "fleet_mapping/ros/conversions.h"
#include "fleet_mapping/sim/world_loader.h"
#include "rostest_helpers.h"

namespace fm = fleet_mapping;

TEST(Exploration, TwoRobotsExploreTheOfficeByThemselves) {
  ros::NodeHandle nh, pnh("~");
  const fm::sim::World world = fm::sim::loadWorldFile(pnh.param<std::string>("world", ""));
  const double target = pnh.param("coverage", 0.9), wall_timeout = pnh.param("wall_timeout", 400.0);
  const fm::OccupancyGridData truth = fm::eval::groundTruthGrid(world, 0.05, 0.05, 0.34, world.findRobot("robot1")->pose);  // floor clearance, robot height
  fm::OccupancyGridData map;
  fm::ExplorationStatus::ConstPtr status;
  ros::Subscriber map_sub = nh.subscribe<nav_msgs::OccupancyGrid>("/map", 1, [&](const nav_msgs::OccupancyGrid::ConstPtr& m) {
    std::string why;
    fm::ros_conv::fromOccupancyGridMsg(*m, map, why);
  });
  ros::Subscriber status_sub = nh.subscribe<fm::ExplorationStatus>(
      "/exploration/status", 1, [&](const fm::ExplorationStatus::ConstPtr& s) { status = s; });
  double covered = 0.0;
  ros::WallTime next_report = ros::WallTime::now();
  fm_rostest::spinUntil(
      [&] {
        covered = map.width > 0 ? fm::eval::coverageOf(truth, map) : 0.0;
        if (ros::WallTime::now() >= next_report) {
          next_report += ros::WallDuration(20.0);
          std::printf("exploration_test: sim %.0f s, coverage %.3f, goals %u (failed %u)\n", ros::Time::now().toSec(),
                      covered, status ? status->goals_given : 0, status ? status->goals_failed : 0);
          std::fflush(stdout);
        }
        return covered >= target;
      },
      wall_timeout);
  std::printf("exploration_test: coverage %.3f at sim %.1f s\n", covered, ros::Time::now().toSec());
  EXPECT_GE(covered, target) << "the merged map covers " << covered << " of the reachable free area";
  ASSERT_TRUE(status) << "no /exploration/status";
  EXPECT_GT(status->goals_given, 2u);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "exploration_test");
  ros::AsyncSpinner spinner(0);
  return RUN_ALL_TESTS();
}
