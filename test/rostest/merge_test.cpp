// The merger in the simulator with known initial poses: TF, /map, and wall cells within one cell.
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <std_msgs/String.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <cstdio>

#include "fleet_mapping/merging/merge_params.h"
#include "fleet_mapping/ros/conversions.h"
#include "fleet_mapping/ros/params.h"
#include "rostest_helpers.h"

namespace fm = fleet_mapping;
using fm_rostest::waitFor;

namespace {

// Wall cells of `robot` (its pose in the world) that /map does not have within one cell.
int missingWalls(const nav_msgs::OccupancyGrid& robot, const fm::Pose2D& pose, const nav_msgs::OccupancyGrid& merged,
                 int& walls) {
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw), r = robot.info.resolution, R = merged.info.resolution;
  int missing = 0;
  walls = 0;
  for (uint32_t y = 0; y < robot.info.height; ++y)
    for (uint32_t x = 0; x < robot.info.width; ++x) {
      if (robot.data[y * robot.info.width + x] < 50) continue;
      const double lx = robot.info.origin.position.x + r * (x + 0.5), ly = robot.info.origin.position.y + r * (y + 0.5);
      const double wx = pose.x + c * lx - s * ly, wy = pose.y + s * lx + c * ly;
      const int mx = static_cast<int>(std::floor((wx - merged.info.origin.position.x) / R));
      const int my = static_cast<int>(std::floor((wy - merged.info.origin.position.y) / R));
      bool found = false;
      for (int dy = -1; dy <= 1 && !found; ++dy)
        for (int dx = -1; dx <= 1 && !found; ++dx) {
          const int u = mx + dx, v = my + dy;
          found = u >= 0 && v >= 0 && u < static_cast<int>(merged.info.width) && v < static_cast<int>(merged.info.height) &&
                  merged.data[v * merged.info.width + u] >= 50;
        }
      ++walls, missing += !found;
    }
  return missing;
}

}  // namespace

TEST(Merge, KnownPosesPlaceEachRobotsMapExactly) {
  ros::NodeHandle nh, pnh("~");
  const fm::ros_conv::RosParamSource params(pnh);
  tf2_ros::Buffer tf;
  tf2_ros::TransformListener listener(tf);
  fm_rostest::spinUntil([] { return false; }, 8.0);  // let both mappers see a few frames
  for (const std::string robot : {"robot1", "robot2"}) {
    const auto expected = fm::merging::readInitialPose(params, robot);
    ASSERT_TRUE(expected) << robot;
    std::string err;
    ASSERT_TRUE(fm_rostest::spinUntil([&] { return tf.canTransform("map", robot + "/map", ros::Time(0), &err); }, 20.0)) << err;
    const fm::Pose2D got = fm::ros_conv::toPose2D(tf.lookupTransform("map", robot + "/map", ros::Time(0)).transform);
    EXPECT_NEAR(got.x, expected->x, 1e-6) << robot;
    EXPECT_NEAR(got.y, expected->y, 1e-6) << robot;
    EXPECT_NEAR(std::remainder(got.yaw - expected->yaw, 2 * M_PI), 0.0, 1e-6) << robot;
    const auto own = waitFor<nav_msgs::OccupancyGrid>(nh, "/" + robot + "/map", 10.0);
    ASSERT_TRUE(own) << robot;
    // A /map composed after this robot map arrived.
    nav_msgs::OccupancyGrid::ConstPtr merged;
    ros::Subscriber sub = nh.subscribe<nav_msgs::OccupancyGrid>("/map", 2, [&](const auto& m) {
      if (m->header.stamp > own->header.stamp + ros::Duration(0.5)) merged = m;
    });
    ASSERT_TRUE(fm_rostest::spinUntil([&] { return static_cast<bool>(merged); }, 15.0)) << "no fresh /map";
    EXPECT_EQ(merged->header.frame_id, "map");
    int walls = 0;
    const int missing = missingWalls(*own, *expected, *merged, walls);
    std::printf("merge: %s: %d wall cells, %d not within one cell in /map\n", robot.c_str(), walls, missing);
    EXPECT_GT(walls, 100) << robot;  // one standing view each
    // The robot maps on while standing (a few noisy wall cells change between its map here and the one /map was
    // composed from: 3 of ~250 in a fresh clone's run on a loaded machine); a wrong placement misses nearly all.
    EXPECT_LE(missing, walls / 50) << robot;
  }
  const auto status = waitFor<std_msgs::String>(nh, "/map_merge/status", 5.0);
  ASSERT_TRUE(status);
  EXPECT_NE(status->data.find("robot1: known initial pose"), std::string::npos) << status->data;
  EXPECT_NE(status->data.find("robot2: known initial pose"), std::string::npos) << status->data;
}

TEST(Merge, RobotsJoinAndLeaveAtRunTimeAndABadMapIsReportedNotFatal) {
  ros::NodeHandle nh;
  auto statusHas = [&](const std::string& text, bool want) {
    std::string last;
    ros::Subscriber sub = nh.subscribe<std_msgs::String>("/map_merge/status", 5, [&](const auto& m) { last = m->data; });
    const bool ok = fm_rostest::spinUntil([&] { return (last.find(text) != std::string::npos) == want && !last.empty(); }, 15.0);
    if (!ok) std::printf("merge: status was:\n%s", last.c_str());
    return ok;
  };
  {
    ros::Publisher bad = nh.advertise<nav_msgs::OccupancyGrid>("/robot3/map", 1, true);
    nav_msgs::OccupancyGrid m;
    m.header.frame_id = "robot3/map";
    m.info.width = 10, m.info.height = 10, m.info.resolution = 0.05;
    m.data.assign(50, 0);  // half the cells it claims
    bad.publish(m);
    EXPECT_TRUE(statusHas("robot3: bad map message", true));
    const auto merged = waitFor<nav_msgs::OccupancyGrid>(nh, "/map", 5.0);
    EXPECT_TRUE(merged) << "the merger stopped publishing";
  }  // robot3's publisher is gone: it leaves
  EXPECT_TRUE(statusHas("robot3", false));
  EXPECT_TRUE(statusHas("robot2: known initial pose", true));
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "merge_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
