// exploration_node alone against a scripted world (this test publishes the map, the robots' TF and their planner
// and mission status): no map yet, an all-unknown map, a malformed map and one whose size changes; a robot whose
// planner finds no path gets another frontier; a robot whose TF stops (its nodes killed) is skipped with a warning
// and its frontier goes to the other.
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
// at y 1.2..2.8 (near robot1) and one at y 7.2..8.8 (near robot2), unknown beyond; unknown everywhere if blank.
nav_msgs::OccupancyGrid room(bool blank, int width = 200) {
  nav_msgs::OccupancyGrid m;
  m.header.frame_id = "map";
  m.info.resolution = 0.05, m.info.width = width, m.info.height = 200;
  m.info.origin.orientation.w = 1.0;
  m.data.assign(static_cast<size_t>(width) * 200, -1);
  for (int y = 0; y < 200 && !blank; ++y)
    for (int x = 0; x < width; ++x) {
      const double cx = (x + 0.5) * 0.05, cy = (y + 0.5) * 0.05;
      const bool door = (cy > 1.2 && cy < 2.8) || (cy > 7.2 && cy < 8.8);
      int8_t& v = m.data[static_cast<size_t>(y) * width + x];
      if (x < 2 || y < 2 || y >= 198 || (cx >= 4.0 && cx < 4.1 && !door)) v = 100;
      else if (cx < 4.1) v = 0;
    }
  return m;
}

geometry_msgs::TransformStamped at(const std::string& child, double x, double y, const ros::Time& t) {
  geometry_msgs::TransformStamped tf;
  tf.header.frame_id = "map", tf.header.stamp = t, tf.child_frame_id = child;
  tf.transform.translation.x = x, tf.transform.translation.y = y, tf.transform.rotation.w = 1.0;
  return tf;
}

}  // namespace

TEST(ExplorationFaults, BadMapsNoPathAndAKilledRobot) {
  ros::NodeHandle nh;
  std::map<std::string, geometry_msgs::PoseStamped> goals;
  fleet_mapping::ExplorationStatus::ConstPtr status;
  std::vector<ros::Subscriber> subs;
  for (const std::string r : {"robot1", "robot2"})
    subs.push_back(nh.subscribe<geometry_msgs::PoseStamped>("/" + r + "/goal_pose", 5, [&goals, r](const geometry_msgs::PoseStamped::ConstPtr& g) { goals[r] = *g; }));
  subs.push_back(nh.subscribe<fleet_mapping::ExplorationStatus>("/exploration/status", 5, [&](const fleet_mapping::ExplorationStatus::ConstPtr& s) { status = s; }));
  ros::Publisher map_pub = nh.advertise<nav_msgs::OccupancyGrid>("/map", 1, true);
  ros::Publisher planner1 = nh.advertise<std_msgs::String>("/robot1/planner_status", 1, true);
  tf2_ros::StaticTransformBroadcaster statics;
  tf2_ros::TransformBroadcaster tf;
  statics.sendTransform({at("robot1/map", 0, 0, ros::Time::now()), at("robot2/map", 0, 0, ros::Time::now())});
  bool robot2_alive = true;
  ros::Timer poses = nh.createTimer(ros::Duration(0.1), [&](const ros::TimerEvent&) {
    tf.sendTransform(at("robot1/base_link", 1.0, 2.0, ros::Time::now()));
    if (robot2_alive) tf.sendTransform(at("robot2/base_link", 1.0, 8.0, ros::Time::now()));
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
  // The room: each robot to the door before it, goals in its own map frame.
  map_pub.publish(room(false));
  ASSERT_TRUE(fm_rostest::spinUntil([&] { return goals.size() == 2; }, 10.0)) << "goals for " << goals.size() << " robots";
  EXPECT_EQ(goals["robot1"].header.frame_id, "robot1/map");
  fm_rostest::spinUntil([&] { return frontierOf("robot1").has_goal && frontierOf("robot2").has_goal; }, 5.0);
  EXPECT_LT(frontierOf("robot1").frontier.y, 5.0);
  EXPECT_GT(frontierOf("robot2").frontier.y, 5.0);
  // A malformed map (data of the wrong size) and a wider one: ignored with a warning / taken; the node goes on.
  nav_msgs::OccupancyGrid bad = room(false);
  bad.data.resize(10);
  map_pub.publish(bad);
  map_pub.publish(room(false, 240));
  // robot2's nodes die: its TF stops; it is skipped and its door is free again.
  robot2_alive = false;
  ASSERT_TRUE(fm_rostest::spinUntil([&] { return frontierOf("robot2").state == "no pose"; }, 10.0)) << frontierOf("robot2").state;
  // robot1's planner finds no path to its door: it is sent to the other one, robot2's.
  std_msgs::String refused;
  refused.data = "no path (new goal): 0.00 m, 3.0 ms";
  planner1.publish(refused);
  ASSERT_TRUE(fm_rostest::spinUntil([&] { return frontierOf("robot1").has_goal && frontierOf("robot1").frontier.y > 5.0; }, 10.0))
      << "robot1's frontier y " << frontierOf("robot1").frontier.y;
  EXPECT_GE(status->goals_failed, 1u);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "exploration_faults_test");
  return RUN_ALL_TESTS();
}
