// Conversions between the cores and ROS messages: no roscore needed.
#include <gtest/gtest.h>

#include <limits>

#include <cmath>
#include <cstring>

#include "fleet_mapping/ros/box_detection_conversions.h"
#include "fleet_mapping/ros/conversions.h"
#include "fleet_mapping/ros/params.h"

namespace rc = fleet_mapping::ros_conv;

namespace {
fleet_mapping::DepthImage ramp(int w, int h) {
  fleet_mapping::DepthImage img(w, h);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) img.at(u, v) = (u + v) % 7 == 0 ? NAN : 0.5f + 0.01f * (u + v);
  return img;
}
}  // namespace

TEST(Conversions, CloudRoundTripKeepsDepthAndGeometry) {
  fleet_mapping::sim::DepthCameraSettings s;
  s.width = 32;
  s.height = 24;
  const auto k = fleet_mapping::sim::intrinsicsFor(s);
  const auto img = ramp(32, 24);
  const sensor_msgs::PointCloud2 cloud = rc::toPointCloud2(img, k, "cam", ros::Time(5.0));
  EXPECT_EQ(cloud.point_step, 12u);
  EXPECT_EQ(cloud.width, 32u);
  EXPECT_EQ(cloud.height, 24u);
  EXPECT_FALSE(cloud.is_dense);
  fleet_mapping::DepthImage back;
  std::string why;
  ASSERT_TRUE(rc::depthFromPointCloud2(cloud, back, why)) << why;
  for (size_t i = 0; i < img.depth.size(); ++i) {
    if (std::isnan(img.depth[i])) {
      EXPECT_TRUE(std::isnan(back.depth[i]));
    } else {
      EXPECT_FLOAT_EQ(back.depth[i], img.depth[i]);
    }
  }
  // x of pixel (31, 0) is (u - cx) / fx * z
  float x;
  std::memcpy(&x, &cloud.data[31 * 12], 4);
  EXPECT_NEAR(x, (31 - k.cx) / k.fx * img.at(31, 0), 1e-6);
}

TEST(Conversions, MalformedCloudsAreRefusedWithAReason) {
  fleet_mapping::sim::DepthCameraSettings s;
  s.width = 8;
  s.height = 6;
  sensor_msgs::PointCloud2 cloud = rc::toPointCloud2(ramp(8, 6), fleet_mapping::sim::intrinsicsFor(s), "c", {});
  fleet_mapping::DepthImage out;
  std::string why;
  sensor_msgs::PointCloud2 short_data = cloud;
  short_data.data.resize(10);
  EXPECT_FALSE(rc::depthFromPointCloud2(short_data, out, why));
  EXPECT_NE(why.find("shorter"), std::string::npos);
  sensor_msgs::PointCloud2 flat = cloud;
  flat.height = 1;
  flat.width = 48;
  EXPECT_FALSE(rc::depthFromPointCloud2(flat, out, why));
  EXPECT_NE(why.find("not organised"), std::string::npos);
  sensor_msgs::PointCloud2 no_z = cloud;
  no_z.fields.pop_back();
  EXPECT_FALSE(rc::depthFromPointCloud2(no_z, out, why));
  EXPECT_NE(why.find("no float32 z"), std::string::npos);
}

// What every map subscriber (costmap, planner, merger, exploration) is protected by.
TEST(Conversions, MalformedMapMessagesAreRefusedWithAReason) {
  nav_msgs::OccupancyGrid m;
  m.info.width = 4, m.info.height = 3, m.info.resolution = 0.05f;
  m.info.origin.orientation.w = 1.0;
  m.data.assign(12, 0);
  fleet_mapping::OccupancyGridData g;
  std::string why;
  ASSERT_TRUE(rc::fromOccupancyGridMsg(m, g, why)) << why;
  auto refused = [&](nav_msgs::OccupancyGrid bad, const char* expect) {
    const bool ok = rc::fromOccupancyGridMsg(bad, g, why);
    return !ok && why.find(expect) != std::string::npos;
  };
  nav_msgs::OccupancyGrid wrong_size = m, nan_origin = m, huge = m, zero = m;
  wrong_size.data.resize(11);
  nan_origin.info.origin.position.x = NAN;
  huge.info.resolution = 1e30f;
  zero.info.resolution = 0.0f;
  EXPECT_TRUE(refused(wrong_size, "width * height")) << why;
  EXPECT_TRUE(refused(nan_origin, "not finite")) << why;
  EXPECT_TRUE(refused(huge, "0.001..10 m")) << why;
  EXPECT_TRUE(refused(zero, "0.001..10 m")) << why;
}

TEST(Conversions, PoseAndTransformRoundTrip) {
  const fleet_mapping::Pose2D p{1.5, -2.0, 2.8};
  const auto back = rc::toPose2D(rc::toPose(p));
  EXPECT_NEAR(back.x, 1.5, 1e-12);
  EXPECT_NEAR(back.yaw, 2.8, 1e-12);
  const auto t = rc::toTransform(p, "robot1/odom", "robot1/base_link", ros::Time(3.0));
  EXPECT_EQ(t.header.frame_id, "robot1/odom");
  EXPECT_EQ(t.child_frame_id, "robot1/base_link");
  EXPECT_NEAR(t.transform.rotation.z, std::sin(1.4), 1e-12);
  const auto from_tf = rc::toPose2D(t.transform);
  EXPECT_NEAR(from_tf.x, 1.5, 1e-12);
  EXPECT_NEAR(from_tf.y, -2.0, 1e-12);
  EXPECT_NEAR(from_tf.yaw, 2.8, 1e-12);
}

TEST(Conversions, DepthImageAndCameraInfoFollowRep118) {
  fleet_mapping::sim::DepthCameraSettings s;
  const auto k = fleet_mapping::sim::intrinsicsFor(s);
  const auto info = rc::toCameraInfo(k, "cam", ros::Time(1.0));
  EXPECT_DOUBLE_EQ(info.K[0], k.fx);
  EXPECT_DOUBLE_EQ(info.K[2], k.cx);
  EXPECT_DOUBLE_EQ(info.P[5], k.fy);
  const auto img = rc::toDepthImageMsg(ramp(4, 3), "cam", ros::Time(1.0));
  EXPECT_EQ(img.encoding, "32FC1");
  EXPECT_EQ(img.step, 16u);
  EXPECT_EQ(img.data.size(), 48u);
}

TEST(Params, TfPrefixFromNamespace) {
  EXPECT_EQ(rc::tfPrefixForNamespace("/robot1"), "robot1/");
  EXPECT_EQ(rc::tfPrefixForNamespace("/robot1/"), "robot1/");
  EXPECT_EQ(rc::tfPrefixForNamespace("/"), "");
}

TEST(Conversions, BoxDetectionsCarryNineFiniteKeypoints) {
  fleet_mapping::ros_conv::BoxPixels px;
  for (int k = 0; k < 9; ++k) px[k] = {10.0 * k, 480.0 - k};
  fleet_mapping::BoxDetection d = fleet_mapping::ros_conv::toBoxDetectionMsg("box", 0.9, px, 640, 480);
  ASSERT_EQ(d.u_normalized.size(), 9u);
  EXPECT_NEAR(d.u_normalized[8], 80.0 / 640.0, 1e-12);
  EXPECT_NEAR(d.v_normalized[0], 1.0, 1e-12);
  fleet_mapping::ros_conv::BoxPixels back;
  std::string why;
  ASSERT_TRUE(fleet_mapping::ros_conv::keypointsOf(d, back, why)) << why;
  EXPECT_EQ(back[3], px[3]);
  d.v[4] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(fleet_mapping::ros_conv::keypointsOf(d, back, why));
  EXPECT_NE(why.find("keypoint 4"), std::string::npos) << why;
  d.u.pop_back();
  EXPECT_FALSE(fleet_mapping::ros_conv::keypointsOf(d, back, why));
  EXPECT_NE(why.find("9 keypoints"), std::string::npos) << why;
}
