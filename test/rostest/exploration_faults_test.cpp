// exploration_node alone against a scripted world (this test publishes the map, robot1's and robot3's TF and
// robot1's planner status; robot2's pose comes from a node of its own): no map yet, an all-unknown map, a malformed
// map and one whose size changes; a robot whose nodes are killed (robot2's pose node) is skipped with a warning and
// its frontier goes to another; a robot whose planner finds no path gets another frontier; a robot not placed in the
// merged map (robot3) explores its own map until it is placed, then the merged one.
#include <cstdlib>
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <std_msgs/String.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <map>

#include "fleet_mapping/ExplorationStatus.h"
#include "rostest_helpers.h"

namespace {

// 10 m x 10 m at 5 cm in frame map, walls round it; known free for x < 4 m, a wall at x = 4 m with a 1.6 m door
// at y 1.2..2.8 (near robot1) and one at y 7.2..8.8 (near robot2), and one at y 4.2..5.8 if middle; unknown
// beyond; unknown everywhere if blank.
nav_msgs::OccupancyGrid room(bool blank, int width = 200, bool middle = false, const std::string& frame = "map") {
  nav_msgs::OccupancyGrid m;
  m.header.frame_id = frame;
  m.info.resolution = 0.05, m.info.width = width, m.info.height = 200;
  m.info.origin.orientation.w = 1.0;
  m.data.assign(static_cast<size_t>(width) * 200, -1);
  for (int y = 0; y < 200 && !blank; ++y)
    for (int x = 0; x < width; ++x) {
      const double cx = (x + 0.5) * 0.05, cy = (y + 0.5) * 0.05;
      const bool door = (cy > 1.2 && cy < 2.8) || (cy > 7.2 && cy < 8.8) || (middle && cy > 4.2 && cy < 5.8);
      int8_t& v = m.data[static_cast<size_t>(y) * width + x];
      if (x < 2 || y < 2 || y >= 198 || (cx >= 4.0 && cx < 4.1 && !door)) v = 100;
      else if (cx < 4.1) v = 0;
    }
  return m;
}

geometry_msgs::TransformStamped at(const std::string& parent, const std::string& child, double x, double y,
                                   const ros::Time& t) {
  geometry_msgs::TransformStamped tf;
  tf.header.frame_id = parent, tf.header.stamp = t, tf.child_frame_id = child;
  tf.transform.translation.x = x, tf.transform.translation.y = y, tf.transform.rotation.w = 1.0;
  return tf;
}

}  // namespace

TEST(ExplorationFaults, BadMapsAKilledRobotNoPathAndARobotNotPlaced) {
  ros::NodeHandle nh;
  std::map<std::string, geometry_msgs::PoseStamped> goals;
  fleet_mapping::ExplorationStatus::ConstPtr status;
  std::vector<ros::Subscriber> subs;
  for (const std::string r : {"robot1", "robot2", "robot3"})
    subs.push_back(nh.subscribe<geometry_msgs::PoseStamped>("/" + r + "/goal_pose", 5, [&goals, r](const geometry_msgs::PoseStamped::ConstPtr& g) { goals[r] = *g; }));
  subs.push_back(nh.subscribe<fleet_mapping::ExplorationStatus>("/exploration/status", 5, [&](const fleet_mapping::ExplorationStatus::ConstPtr& s) { status = s; }));
  ros::Publisher map_pub = nh.advertise<nav_msgs::OccupancyGrid>("/map", 1, true);
  ros::Publisher own_map3 = nh.advertise<nav_msgs::OccupancyGrid>("/robot3/map", 1, true);
  ros::Publisher planner1 = nh.advertise<std_msgs::String>("/robot1/planner_status", 1, true);
  tf2_ros::StaticTransformBroadcaster statics;
  tf2_ros::TransformBroadcaster tf;
  std::vector<geometry_msgs::TransformStamped> placed = {at("map", "robot1/map", 0, 0, ros::Time::now()),
                                                         at("map", "robot2/map", 0, 0, ros::Time::now())};
  statics.sendTransform(placed);
  ros::Timer poses = nh.createTimer(ros::Duration(0.1), [&](const ros::TimerEvent&) {
    tf.sendTransform(at("map", "robot1/base_link", 1.0, 2.0, ros::Time::now()));
    tf.sendTransform(at("robot3/map", "robot3/base_link", 1.0, 7.5, ros::Time::now()));  // not placed yet
  });
  auto frontierOf = [&](const std::string& robot) {
    for (const auto& r : status->robots) if (r.robot == robot) return r;
    return fleet_mapping::RobotExploration{};
  };
  // No map yet, then an all-unknown one: nothing sent, nothing "explored".
  fm_rostest::spinUntil([] { return false; }, 2.0);
  EXPECT_TRUE(goals.empty());
  map_pub.publish(room(true));
  ASSERT_TRUE(fm_rostest::spinUntil([&] { return status && status->header.stamp.toSec() > 0; }, 10.0)) << "no status";
  fm_rostest::spinUntil([] { return false; }, 3.0);
  EXPECT_TRUE(goals.empty());
  EXPECT_FALSE(status->explored) << "an all-unknown map is not explored";
  // The room: each robot to the door before it, goals in its own map frame; robot3 to its own map's door.
  map_pub.publish(room(false));
  own_map3.publish(room(false, 200, false, "robot3/map"));
  ASSERT_TRUE(fm_rostest::spinUntil([&] { return goals.size() == 3; }, 10.0)) << "goals for " << goals.size() << " robots";
  EXPECT_EQ(goals["robot1"].header.frame_id, "robot1/map");
  EXPECT_EQ(goals["robot3"].header.frame_id, "robot3/map");
  EXPECT_GT(goals["robot3"].pose.position.y, 6.0) << "robot3 stands at y 7.5 in its own map, by its door at y 8";
  // the status may come a cycle after the goals
  EXPECT_TRUE(fm_rostest::spinUntil([&] { return frontierOf("robot3").state.rfind("alone", 0) == 0; }, 5.0))
      << frontierOf("robot3").state;
  fm_rostest::spinUntil([&] { return frontierOf("robot1").has_goal && frontierOf("robot2").has_goal; }, 5.0);
  EXPECT_LT(frontierOf("robot1").frontier.y, 5.0);
  EXPECT_GT(frontierOf("robot2").frontier.y, 5.0);
  // A malformed map (data of the wrong size) and a wider one: ignored with a warning / taken; the node goes on.
  nav_msgs::OccupancyGrid bad = room(false);
  bad.data.resize(10);
  map_pub.publish(bad);
  map_pub.publish(room(false, 240));
  // robot2's nodes die: its TF stops; it is skipped and its door is free again.
  ASSERT_EQ(std::system("rosnode kill /robot2_pose > /dev/null"), 0) << "rosnode kill /robot2_pose failed";
  ASSERT_TRUE(fm_rostest::spinUntil([&] { return frontierOf("robot2").state == "no pose"; }, 10.0)) << frontierOf("robot2").state;
  // robot1's planner finds no path to its door: it is sent to the other one, robot2's.
  std_msgs::String refused;
  refused.data = "no path (new goal): 0.00 m, 3.0 ms";
  planner1.publish(refused);
  ASSERT_TRUE(fm_rostest::spinUntil([&] { return frontierOf("robot1").has_goal && frontierOf("robot1").frontier.y > 5.0; }, 10.0))
      << "robot1's frontier y " << frontierOf("robot1").frontier.y;
  EXPECT_GE(status->goals_failed, 1u);
  // The merger places robot3 2.5 m down (at y 5 in map) and the room gets a middle door: robot3 explores the merged
  // map now, its goal still in its own map frame (2.5 m up from where it is in map).
  placed.push_back(at("map", "robot3/map", 0, -2.5, ros::Time::now()));
  statics.sendTransform(placed);
  map_pub.publish(room(false, 240, true));
  goals.erase("robot3");
  ASSERT_TRUE(fm_rostest::spinUntil([&] { return frontierOf("robot3").state == "exploring" && goals.count("robot3"); }, 10.0))
      << "robot3: " << frontierOf("robot3").state;
  EXPECT_NEAR(frontierOf("robot3").frontier.y, 5.0, 0.8) << "the middle door, nearest to it in map";
  EXPECT_EQ(goals["robot3"].header.frame_id, "robot3/map");
  EXPECT_NEAR(goals["robot3"].pose.position.y, frontierOf("robot3").approach.y + 2.5, 0.05);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "exploration_faults_test");
  return RUN_ALL_TESTS();
}
