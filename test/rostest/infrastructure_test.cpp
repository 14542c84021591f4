// Moves a box onto robot1's path while it drives and checks the static map, the costmap, the path and the drive.
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Path.h>
#include <std_msgs/String.h>

#include <cmath>
#include <cstdio>

#include "fleet_mapping/MoveObject.h"
#include "fleet_mapping/ObstacleArray.h"
#include "fleet_mapping/ros/conversions.h"
#include "fleet_mapping/ros/params.h"
#include "fleet_mapping/sim/collision.h"
#include "fleet_mapping/sim/world_loader.h"
#include "rostest_helpers.h"

namespace fm = fleet_mapping;

namespace {

// The value of the cell under (x, y) of an OccupancyGrid (map frame, no origin yaw); -2 when outside.
int cellAt(const nav_msgs::OccupancyGrid& g, double x, double y) {
  const int cx = static_cast<int>(std::floor((x - g.info.origin.position.x) / g.info.resolution));
  const int cy = static_cast<int>(std::floor((y - g.info.origin.position.y) / g.info.resolution));
  if (cx < 0 || cy < 0 || cx >= static_cast<int>(g.info.width) || cy >= static_cast<int>(g.info.height)) return -2;
  return g.data[static_cast<size_t>(cy) * g.info.width + cx];
}

void moveInWorld(fm::sim::World& w, const std::string& name, double x, double y, double yaw) {
  for (auto& p : w.prisms)
    if (p.label == "object/" + name) p.center = {x, y}, p.yaw = yaw;
}

}  // namespace

TEST(Infrastructure, AMovedBoxReachesTheMapAndCostmapInTimeAndTheRobotDrivesAroundIt) {
  ros::NodeHandle nh, pnh("~");
  std::vector<double> goal, to;
  ASSERT_TRUE(pnh.getParam("goal", goal) && goal.size() == 2);
  ASSERT_TRUE(pnh.getParam("move_to", to) && to.size() == 3);
  const double time_threshold = pnh.param("time_threshold", 2.0);
  fm::sim::World world = fm::sim::loadWorldFile(pnh.param<std::string>("world", ""));
  const auto model = fm::ros_conv::robotModelOf(nh);
  ASSERT_TRUE(model) << "no robot_description";
  const Eigen::Vector3d from = world.objects.back().position;  // box1, the office_cameras world's own object
  ASSERT_EQ(world.objects.back().name, "box1");

  fm_rostest::MapListener map(nh, "/map"), costmap(nh, "costmap");
  double min_clearance = 1e9;
  fm::Pose2D truth;
  bool moved = false;
  ros::Subscriber s1 = nh.subscribe<geometry_msgs::PoseStamped>("ground_truth/pose", 100, [&](const auto& m) {
    truth = fm::ros_conv::toPose2D(m->pose);
    min_clearance = std::min(min_clearance, fm::sim::footprintClearance(world, model->footprint, truth, model->height));
  });
  std::string status;
  ros::Subscriber s2 = nh.subscribe<std_msgs::String>("mission_status", 10, [&](const auto& m) {
    if (m->data != status) std::printf("mission: %s\n", m->data.c_str());
    status = m->data;
  });
  nav_msgs::Path::ConstPtr path;
  ros::Subscriber s3 = nh.subscribe<nav_msgs::Path>("goal_path", 5, [&](const auto& m) { path = m; });
  // The cameras must have placed box1 where it stands first: a move they never saw the start of is an addition.
  fm::ObstacleArray::ConstPtr obstacles;
  ros::Subscriber s4 = nh.subscribe<fm::ObstacleArray>("/obstacles", 5, [&](const auto& m) { obstacles = m; });
  auto placed = [&](double x, double y) {
    for (const auto& o : obstacles ? obstacles->obstacles : std::vector<fm::Obstacle>())
      if (std::hypot(o.centre.x - x, o.centre.y - y) < 0.1) return true;
    return false;
  };
  ASSERT_TRUE(fm_rostest::spinUntil([&] { return map.have && costmap.have && placed(from.x(), from.y()); }, 40.0))
      << "no /map, no costmap, or box1 not placed by the cameras at its first place";
  ASSERT_GE(cellAt(map.map, from.x(), from.y()), 50);

  ros::Publisher pub = nh.advertise<geometry_msgs::PoseStamped>("goal_pose", 1, true);
  geometry_msgs::PoseStamped g;
  g.header.frame_id = "map", g.header.stamp = ros::Time::now();
  g.pose.position.x = goal[0], g.pose.position.y = goal[1], g.pose.orientation.w = 1.0;
  pub.publish(g);
  ASSERT_TRUE(fm_rostest::spinUntil([&] { return truth.x > 1.7; }, 40.0)) << "robot1 did not set off; status " << status;

  ros::ServiceClient move = nh.serviceClient<fm::MoveObject>("/move_object");
  fm::MoveObject srv;
  srv.request.name = "box1", srv.request.x = to[0], srv.request.y = to[1], srv.request.yaw = to[2];
  ASSERT_TRUE(move.call(srv) && srv.response.success) << srv.response.message;
  moveInWorld(world, "box1", to[0], to[1], to[2]);
  moved = true;
  const ros::Time moved_at = ros::Time::now();
  std::printf("infrastructure: box1 moved to (%.2f, %.2f) at %.2f s, robot1 at (%.2f, %.2f)\n", to[0], to[1],
              moved_at.toSec(), truth.x, truth.y);

  auto updated = [&] {
    return cellAt(map.map, to[0], to[1]) >= 50 && cellAt(map.map, from.x(), from.y()) == 0 &&
           cellAt(costmap.map, to[0], to[1]) == 100 && cellAt(costmap.map, from.x(), from.y()) < 99;
  };
  ASSERT_TRUE(fm_rostest::spinUntil(updated, 30.0)) << "map at new/old " << cellAt(map.map, to[0], to[1]) << "/"
                                                    << cellAt(map.map, from.x(), from.y()) << ", costmap "
                                                    << cellAt(costmap.map, to[0], to[1]) << "/"
                                                    << cellAt(costmap.map, from.x(), from.y());
  const double latency = (ros::Time::now() - moved_at).toSec();
  std::printf("infrastructure: map and costmap show the move after %.2f s (sim), limit %.2f s\n", latency, time_threshold + 1.0);
  EXPECT_LE(latency, time_threshold + 1.0);

  const bool ended = fm_rostest::spinUntil([&] { return status == "at the goal" || status.rfind("stuck", 0) == 0; }, 100.0);
  ASSERT_TRUE(path) << "no path";
  double nearest = 1e9;
  for (const auto& p : path->poses)
    nearest = std::min(nearest, std::hypot(p.pose.position.x - to[0], p.pose.position.y - to[1]));
  const double error = std::hypot(truth.x - goal[0], truth.y - goal[1]);
  std::printf("infrastructure: %s; last path passes %.2f m from the box centre; final error %.3f m; least clearance %.3f m\n",
              status.c_str(), nearest, error, min_clearance);
  ASSERT_TRUE(ended) << "last status: " << status;
  EXPECT_EQ(status, "at the goal");
  EXPECT_GT(nearest, 0.25 + model->footprintRadius()) << "the last path runs through the box";
  EXPECT_LT(error, 0.10);
  EXPECT_GT(min_clearance, 0.0) << "the footprint touched an obstacle (the box at its new place counts)";
  EXPECT_TRUE(moved);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "infrastructure_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
