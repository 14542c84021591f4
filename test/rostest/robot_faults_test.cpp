// One robot's nodes and the fleet's under faults (robot_faults.test): the sim's /tf and clouds pass through this test, which cuts
// them. Each phase says what the rest must keep doing and what must come back.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Path.h>
#include <ros/network.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>
#include <xmlrpcpp/XmlRpc.h>

#include <csignal>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>

#include "fleet_mapping/ExplorationStatus.h"
#include "rostest_helpers.h"

namespace {

// The process id of a node (its XML-RPC getPid), or -1 when it is not running.
int nodePid(const std::string& node) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName(), args[1] = node;
  if (!ros::master::execute("lookupNode", args, result, payload, false)) return -1;
  std::string host;
  uint32_t port = 0;
  if (!ros::network::splitURI(static_cast<std::string>(payload), host, port)) return -1;
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpc::XmlRpcValue pid_args, pid;
  pid_args[0] = ros::this_node::getName();
  if (!client.execute("getPid", pid_args, pid) || client.isFault() || pid.size() < 3) return -1;
  return static_cast<int>(pid[2]);
}

int knownCells(const nav_msgs::OccupancyGrid& m) {
  int n = 0;
  for (int8_t v : m.data) n += v >= 0;
  return n;
}

struct RobotFaults : ::testing::Test {
  void SetUp() override {
    tf_pub = nh.advertise<tf2_msgs::TFMessage>("/tf", 100);
    cloud_pub = nh.advertise<sensor_msgs::PointCloud2>("/robot1/camera/depth/points", 2);
    map_pub = nh.advertise<nav_msgs::OccupancyGrid>("/robot1/map", 1);
    goal_pub = nh.advertise<geometry_msgs::PoseStamped>("/robot1/goal_pose", 1, true);
    subs.push_back(nh.subscribe<tf2_msgs::TFMessage>("/sim_tf", 100, [this](const tf2_msgs::TFMessage::ConstPtr& m) {
      if (!tf_cut) tf_pub.publish(*m);
    }));
    subs.push_back(nh.subscribe<sensor_msgs::PointCloud2>("/robot1/camera/depth/points_live", 2, [this](const sensor_msgs::PointCloud2::ConstPtr& m) {
      if (!camera_frozen) cloud_pub.publish(*m);
    }));
    subs.push_back(nh.subscribe<sensor_msgs::PointCloud2>("/robot1/band_scan", 10, [this](const sensor_msgs::PointCloud2::ConstPtr&) { ++band_scans; }));
    subs.push_back(nh.subscribe<nav_msgs::OccupancyGrid>("/robot1/costmap", 1, [this](const nav_msgs::OccupancyGrid::ConstPtr& m) { costmap = *m, ++costmaps; }));
    subs.push_back(nh.subscribe<nav_msgs::Path>("/robot1/goal_path", 1, [this](const nav_msgs::Path::ConstPtr& p) { path_poses = p->poses.size(), ++paths; }));
    subs.push_back(nh.subscribe<std_msgs::String>("/robot1/mission_status", 10, [this](const std_msgs::String::ConstPtr& m) {
      if (m->data != mission) std::printf("mission: %s\n", m->data.c_str());
      mission = m->data;
    }));
    subs.push_back(nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 20, [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& a) {
      for (const auto& s : a->status) diagnostics[s.name] = s;
    }));
  }

  // Band scans (clouds the mapper inserted) during the next wall seconds.
  int bandScansDuring(double seconds) {
    const int before = band_scans;
    fm_rostest::spinUntil([] { return false; }, seconds);
    return band_scans - before;
  }
  // Spins (relaying) until `seconds` of wall time have passed since `start`.
  void untilSecondsAfter(const ros::WallTime& start, double seconds) {
    fm_rostest::spinUntil([&] { return (ros::WallTime::now() - start).toSec() >= seconds; }, seconds + 1.0);
  }
  // The node's status `name` at `level` or worse (OK: exactly OK) saying `words`, within `seconds`.
  bool diagnosed(const std::string& name, uint8_t level, const std::string& words, double seconds) {
    return fm_rostest::spinUntil([&] {
      auto it = diagnostics.find(name);
      if (it == diagnostics.end() || it->second.message.find(words) == std::string::npos) return false;
      return level == diagnostic_msgs::DiagnosticStatus::OK ? it->second.level == level : it->second.level >= level;
    }, seconds);
  }
  void sendGoal(double x, double y) {
    geometry_msgs::PoseStamped g;
    g.header.frame_id = "robot1/map", g.header.stamp = ros::Time(0);
    g.pose.position.x = x, g.pose.position.y = y, g.pose.orientation.w = 1.0;
    goal_pub.publish(g);
  }
  // SIGKILLs the node and waits for roslaunch to start it again; its new pid, or -1.
  int killAndWaitForRespawn(const std::string& node) {
    const int pid = nodePid(node);
    if (pid <= 0) return -1;
    ::kill(pid, SIGKILL);
    int again = -1;
    fm_rostest::spinUntil([&] { return (again = nodePid(node)) > 0 && again != pid; }, 20.0);
    std::printf("faults: %s killed (pid %d), back as pid %d\n", node.c_str(), pid, again);
    return again != pid ? again : -1;
  }

  ros::NodeHandle nh;
  ros::Publisher tf_pub, cloud_pub, map_pub, goal_pub;
  std::vector<ros::Subscriber> subs;
  bool tf_cut = false, camera_frozen = false;
  int band_scans = 0, costmaps = 0, paths = 0;
  size_t path_poses = 0;
  nav_msgs::OccupancyGrid costmap;
  std::string mission;
  std::map<std::string, diagnostic_msgs::DiagnosticStatus> diagnostics;
};

}  // namespace

TEST_F(RobotFaults, NodesSurviveFaultsAndRestartsAndPickUp) {
  auto listener = std::make_unique<fm_rostest::MapListener>(nh, "/robot1/map");
  ASSERT_TRUE(fm_rostest::spinUntil([&] { return listener->have && knownCells(listener->map) > 3000 && costmaps > 0; }, 60.0))
      << "no map with 3000 known cells and costmap: " << knownCells(listener->map) << " cells, " << costmaps << " costmaps";
  std::vector<double> goal;
  ASSERT_TRUE(ros::NodeHandle("~").getParam("goal", goal) && goal.size() == 2);
  sendGoal(goal[0], goal[1]);
  ASSERT_TRUE(fm_rostest::spinUntil([&] { return paths > 0 && path_poses > 0; }, 20.0)) << "no path to the goal";

  {  // A 5 s TF gap (odometry gone): the mission stops, the mapper drops clouds and says so; all come back.
    SCOPED_TRACE("TF gap");
    const int known = knownCells(listener->map);
    tf_cut = true;
    const ros::WallTime cut = ros::WallTime::now();
    EXPECT_TRUE(fm_rostest::spinUntil([&] { return mission.find("no fresh pose") != std::string::npos; }, 2.0)) << mission;
    EXPECT_EQ(bandScansDuring(1.0), 0) << "clouds were placed with no odometry";
    EXPECT_TRUE(diagnosed("robot1/mapper: TF", diagnostic_msgs::DiagnosticStatus::WARN, "dropped", 2.0));
    untilSecondsAfter(cut, 5.0);
    const auto& tf_status = diagnostics["robot1/mapper: TF"];  // the last 1 s report fell wholly in the gap
    EXPECT_EQ(tf_status.level, diagnostic_msgs::DiagnosticStatus::ERROR) << tf_status.message;
    tf_cut = false;
    EXPECT_GT(bandScansDuring(3.0), 0) << "the mapper did not map again after the gap";
    EXPECT_TRUE(fm_rostest::spinUntil([&] { return mission.find("no fresh pose") == std::string::npos; }, 5.0)) << mission;
    EXPECT_GE(knownCells(listener->map), known) << "cells were lost";
  }
  {  // The camera frozen 10 s: the mapper says so and keeps its map and TF; mapping resumes.
    SCOPED_TRACE("frozen camera");
    const int known = knownCells(listener->map);
    camera_frozen = true;
    const ros::WallTime frozen = ros::WallTime::now();
    EXPECT_TRUE(diagnosed("robot1/mapper: clouds", diagnostic_msgs::DiagnosticStatus::WARN, "no cloud", 6.0));
    EXPECT_EQ(bandScansDuring(2.0), 0);
    untilSecondsAfter(frozen, 10.0);
    camera_frozen = false;
    EXPECT_GT(bandScansDuring(3.0), 0);
    EXPECT_TRUE(diagnosed("robot1/mapper: clouds", diagnostic_msgs::DiagnosticStatus::OK, "arriving", 4.0));
    EXPECT_GE(knownCells(listener->map), known);
  }
  {  // Malformed maps on the robot's map topic: the costmap and planner refuse them and keep working.
    SCOPED_TRACE("bad map messages");
    const int costmap_pid = nodePid("/robot1/costmap"), planner_pid = nodePid("/robot1/planner");
    const nav_msgs::OccupancyGrid good = listener->map;
    listener.reset();  // this test hears its own bad maps: listen again afterwards
    nav_msgs::OccupancyGrid bad = good;
    bad.data.resize(bad.data.size() / 2);  // wrong size
    map_pub.publish(bad);
    bad = good, bad.info.origin.position.x = std::numeric_limits<double>::quiet_NaN();
    map_pub.publish(bad);
    bad = good, bad.info.resolution = 1e9;
    map_pub.publish(bad);
    fm_rostest::spinUntil([] { return false; }, 2.0);
    EXPECT_EQ(nodePid("/robot1/costmap"), costmap_pid) << "the costmap died";
    EXPECT_EQ(nodePid("/robot1/planner"), planner_pid) << "the planner died";
    const int before = paths;
    sendGoal(goal[0], goal[1]);
    EXPECT_TRUE(fm_rostest::spinUntil([&] { return paths > before && path_poses > 0; }, 10.0)) << "no path after bad maps";
    EXPECT_NEAR(costmap.info.resolution, good.info.resolution, 1e-6);
    EXPECT_NEAR(costmap.info.origin.position.x, good.info.origin.position.x, 1e-6);
    listener = std::make_unique<fm_rostest::MapListener>(nh, "/robot1/map");
    ASSERT_TRUE(fm_rostest::spinUntil([&] { return listener->have; }, 10.0));
  }
  {  // Each node killed in turn: it comes back and picks up; the others go on.
    SCOPED_TRACE("kills");
    const int sim_pid = nodePid("/sim");
    int costmaps_before = costmaps;
    EXPECT_GT(killAndWaitForRespawn("/robot1/costmap"), 0);
    EXPECT_TRUE(fm_rostest::spinUntil([&] { return costmaps > costmaps_before; }, 15.0)) << "no costmap after its restart";
    int before = paths;
    EXPECT_GT(killAndWaitForRespawn("/robot1/planner"), 0);
    fm_rostest::spinUntil([] { return false; }, 2.0);  // it subscribes
    sendGoal(goal[0], goal[1]);
    EXPECT_TRUE(fm_rostest::spinUntil([&] { return paths > before && path_poses > 0; }, 15.0)) << "no path after its restart";
    EXPECT_GT(killAndWaitForRespawn("/robot1/mission"), 0);
    EXPECT_TRUE(fm_rostest::spinUntil([&] { return mission == "following" || mission.find("turning") == 0 || mission == "at the goal"; }, 15.0))
        << "the restarted mission did not take up the path: " << mission;
    const int known = knownCells(listener->map);
    fm_rostest::spinUntil([] { return false; }, 1.5);  // one more autosave
    EXPECT_GT(killAndWaitForRespawn("/robot1/mapper"), 0);
    const size_t wholes = listener->wholes;
    ASSERT_TRUE(fm_rostest::spinUntil([&] { return listener->wholes > wholes; }, 20.0)) << "no map after the mapper's restart";
    EXPECT_GE(knownCells(listener->map), known * 9 / 10) << "the restarted mapper did not resume its map";
    EXPECT_EQ(nodePid("/sim"), sim_pid);
  }
  {  // The fleet's nodes killed: the merger composes /map again, exploration reports again.
    SCOPED_TRACE("fleet kills");
    fm_rostest::MapListener merged(nh, "/map");
    int statuses = 0;
    ros::Subscriber s = nh.subscribe<fleet_mapping::ExplorationStatus>("/exploration/status", 5, [&](const auto&) { ++statuses; });
    EXPECT_TRUE(fm_rostest::spinUntil([&] { return merged.have && statuses > 0; }, 20.0)) << "no /map or exploration status";
    EXPECT_GT(killAndWaitForRespawn("/map_merge"), 0);
    const size_t wholes = merged.wholes;
    EXPECT_TRUE(fm_rostest::spinUntil([&] { return merged.wholes > wholes; }, 20.0)) << "no /map after the merger's restart";
    EXPECT_GT(knownCells(merged.map), 3000);
    EXPECT_GT(killAndWaitForRespawn("/exploration"), 0);
    const int before = statuses;
    EXPECT_TRUE(fm_rostest::spinUntil([&] { return statuses > before; }, 15.0)) << "no status after exploration's restart";
  }
  {  // A second robot publishing clouds as robot1: the mapper refuses to mix them, says so, and maps again after.
    SCOPED_TRACE("two robots with one name");
    const int known = knownCells(listener->map);
    FILE* twin = ::popen("exec rostopic pub -r 2 /robot1/camera/depth/points sensor_msgs/PointCloud2 "
                         "'{header: {frame_id: robot1/camera_depth_optical_frame}}' >/dev/null 2>&1 & echo $!", "r");
    ASSERT_TRUE(twin);
    int twin_pid = -1;
    ASSERT_EQ(std::fscanf(twin, "%d", &twin_pid), 1);
    ::pclose(twin);
    EXPECT_TRUE(diagnosed("robot1/mapper: clouds", diagnostic_msgs::DiagnosticStatus::ERROR, "two cloud sources", 15.0));
    EXPECT_EQ(bandScansDuring(2.0), 0);
    ::kill(twin_pid, SIGTERM);
    EXPECT_TRUE(fm_rostest::spinUntil([&] { return bandScansDuring(1.0) > 0; }, 15.0)) << "no mapping after the twin left";
    EXPECT_GE(knownCells(listener->map), known);
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "robot_faults_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
