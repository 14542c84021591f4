#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Float32.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>

#include "rostest_helpers.h"

using fm_rostest::collect;
using fm_rostest::waitFor;

class SimCloud : public testing::TestWithParam<std::string> {};

TEST_P(SimCloud, ArrivesAtTheConfiguredRateInTheOpticalFrame) {
  ros::NodeHandle nh;
  const std::string robot = GetParam();
  double rate = 0.0;
  ASSERT_TRUE(nh.getParam("/sim/camera/rate_hz", rate));
  const auto clouds = collect<sensor_msgs::PointCloud2>(nh, "/" + robot + "/camera/depth/points", 16, 30.0);
  ASSERT_GE(clouds.size(), 16u);
  const double span = (clouds.back()->header.stamp - clouds.front()->header.stamp).toSec();
  EXPECT_NEAR((clouds.size() - 1) / span, rate, 0.05 * rate);  // sim-time stamps: no jitter
  const auto& c = *clouds.back();
  EXPECT_EQ(c.header.frame_id, robot + "/camera_depth_optical_frame");
  EXPECT_EQ(c.width, 640u);
  EXPECT_EQ(c.height, 480u);
  EXPECT_EQ(c.data.size(), static_cast<size_t>(c.row_step) * c.height);
}

INSTANTIATE_TEST_SUITE_P(BothRobots, SimCloud, testing::Values("robot1", "robot2"));

TEST(Sim, BothRobotsLiveInOneTfTree) {
  ros::NodeHandle nh;
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  const auto p1 = waitFor<geometry_msgs::PoseStamped>(nh, "/robot1/ground_truth/pose", 20.0);
  const auto p2 = waitFor<geometry_msgs::PoseStamped>(nh, "/robot2/ground_truth/pose", 20.0);
  ASSERT_TRUE(p1 && p2);
  std::string err;
  ASSERT_TRUE(fm_rostest::spinUntil(
      [&] { return buffer.canTransform("robot1/base_link", "robot2/base_link", ros::Time(0), &err); }, 10.0))
      << err;
  // Both robots stand still: robot2 seen from robot1 through world is the ground-truth difference.
  const auto t = buffer.lookupTransform("world", "robot2/base_link", ros::Time(0));
  EXPECT_NEAR(t.transform.translation.x, p2->pose.position.x, 0.01);
  EXPECT_NEAR(t.transform.translation.y, p2->pose.position.y, 0.01);
  EXPECT_GT(std::hypot(p2->pose.position.x - p1->pose.position.x, p2->pose.position.y - p1->pose.position.y), 1.0);
}

TEST(Sim, TfChainFromOdomToTheCameraMatchesTheUrdf) {
  ros::NodeHandle nh;
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  fm_rostest::spinUntil([] { return false; }, 1.0);  // let the buffer fill first: older clouds predate it
  const auto cloud = waitFor<sensor_msgs::PointCloud2>(nh, "/robot1/camera/depth/points", 20.0);
  ASSERT_TRUE(cloud);
  std::string err;
  ASSERT_TRUE(fm_rostest::spinUntil(
      [&] { return buffer.canTransform("robot1/odom", cloud->header.frame_id, cloud->header.stamp, &err); }, 10.0))
      << err;
  const auto base_cam = buffer.lookupTransform("robot1/base_link", "robot1/camera_depth_optical_frame", ros::Time(0));
  EXPECT_NEAR(base_cam.transform.translation.x, 0.4, 1e-6);
  EXPECT_NEAR(base_cam.transform.translation.z, 0.2, 1e-6);
}

TEST(Sim, RobotMovesWhenItsTracksAreCommanded) {
  ros::NodeHandle nh;
  const auto before = waitFor<geometry_msgs::PoseStamped>(nh, "/robot1/ground_truth/pose", 20.0);
  const auto odom_before = waitFor<nav_msgs::Odometry>(nh, "/robot1/odom", 20.0);
  ASSERT_TRUE(before && odom_before);
  ros::Publisher left = nh.advertise<std_msgs::Float32>("/robot1/robot/motor/left/speed", 5);
  ros::Publisher right = nh.advertise<std_msgs::Float32>("/robot1/robot/motor/right/speed", 5);
  std_msgs::Float32 speed;
  speed.data = 0.3f;
  const ros::Time start = ros::Time::now();
  fm_rostest::spinUntil(
      [&] {
        left.publish(speed);
        right.publish(speed);
        ros::WallDuration(0.02).sleep();
        return (ros::Time::now() - start).toSec() > 2.0;
      },
      30.0);
  const auto after = waitFor<geometry_msgs::PoseStamped>(nh, "/robot1/ground_truth/pose", 5.0);
  const auto odom_after = waitFor<nav_msgs::Odometry>(nh, "/robot1/odom", 5.0);
  ASSERT_TRUE(after && odom_after);
  const double yaw = 2.0 * std::atan2(before->pose.orientation.z, before->pose.orientation.w);
  const double dx = after->pose.position.x - before->pose.position.x, dy = after->pose.position.y - before->pose.position.y;
  const double forward = dx * std::cos(yaw) + dy * std::sin(yaw);
  EXPECT_GT(forward, 0.3);   // about 0.3 m/s for 2 s, less ramp and slip
  EXPECT_LT(forward, 0.75);
  EXPECT_GT(odom_after->pose.pose.position.x - odom_before->pose.pose.position.x, 0.3);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "sim_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
