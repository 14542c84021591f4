// Sends the simulated robot to a goal behind obstacles and watches it with the simulator's ground truth.
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <std_msgs/String.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <cstdio>

#include "fleet_mapping/ros/conversions.h"
#include "fleet_mapping/ros/params.h"
#include "fleet_mapping/sim/collision.h"
#include "fleet_mapping/sim/world_loader.h"
#include "rostest_helpers.h"

namespace fm = fleet_mapping;

TEST(Mission, DrivesAroundObstaclesToTheGoalWithoutTouchingAnything) {
  ros::NodeHandle nh, pnh("~");
  std::vector<double> goal;
  ASSERT_TRUE(pnh.getParam("goal", goal) && goal.size() == 2);
  const fm::sim::World world = fm::sim::loadWorldFile(pnh.param<std::string>("world", ""));
  const auto model = fm::ros_conv::robotModelOf(nh);
  ASSERT_TRUE(model) << "no robot_description";
  double min_clearance = 1e9, travelled = 0.0;
  fm::Pose2D truth, previous;
  size_t samples = 0;
  ros::Subscriber s1 = nh.subscribe<geometry_msgs::PoseStamped>("ground_truth/pose", 100, [&](const auto& m) {
    truth = fm::ros_conv::toPose2D(m->pose);
    if (samples++ > 0) travelled += std::hypot(truth.x - previous.x, truth.y - previous.y);
    previous = truth;
    min_clearance = std::min(min_clearance, fm::sim::footprintClearance(world, model->footprint, truth, model->height));
  });
  std::string status;
  ros::Subscriber s2 = nh.subscribe<std_msgs::String>("mission_status", 10, [&](const auto& m) {
    if (m->data != status) std::printf("mission: %s\n", m->data.c_str());
    status = m->data;
  });
  tf2_ros::Buffer tf;
  tf2_ros::TransformListener listener(tf);
  std::string err;
  ASSERT_TRUE(fm_rostest::spinUntil([&] { return tf.canTransform("robot1/map", "robot1/base_link", ros::Time(0), &err); }, 30.0)) << err;
  ros::Publisher pub = nh.advertise<geometry_msgs::PoseStamped>("goal_pose", 1, true);
  geometry_msgs::PoseStamped g;
  g.header.frame_id = "robot1/map";
  g.header.stamp = ros::Time::now();
  g.pose.position.x = goal[0], g.pose.position.y = goal[1], g.pose.orientation.w = 1.0;
  pub.publish(g);
  const ros::Time start = ros::Time::now();
  const bool ended = fm_rostest::spinUntil([&] { return status == "at the goal" || status.rfind("stuck", 0) == 0; },
                                           pnh.param("wall_timeout", 100.0));
  ASSERT_TRUE(tf.canTransform("robot1/map", "robot1/base_link", ros::Time(0), &err)) << err;
  const auto belief = tf.lookupTransform("robot1/map", "robot1/base_link", ros::Time(0));
  const double error = std::hypot(truth.x - goal[0], truth.y - goal[1]);
  const double localisation = std::hypot(truth.x - belief.transform.translation.x, truth.y - belief.transform.translation.y);
  std::printf("mission: %s after %.1f s (sim), %.2f m travelled, %zu truth samples\n", status.c_str(),
              (ros::Time::now() - start).toSec(), travelled, samples);
  std::printf("mission: final error %.3f m (ground truth to goal), mapper's pose off by %.3f m, "
              "least footprint clearance %.3f m\n", error, localisation, min_clearance);
  ASSERT_TRUE(ended) << "last status: " << status;
  EXPECT_EQ(status, "at the goal");
  EXPECT_LT(error, 0.10);
  EXPECT_GT(min_clearance, 0.0) << "the footprint touched an obstacle";
  EXPECT_GT(travelled, std::hypot(goal[0] - 1.5, goal[1] - 3.0));  // it went around, not through
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "mission_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
