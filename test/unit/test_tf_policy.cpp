// The TF policy: data placed at its own stamp or dropped (and counted) for the stated reason.
#include <gtest/gtest.h>
#include <ros/time.h>
#include <tf2_ros/buffer.h>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/ros/tf_policy.h"

namespace fm = fleet_mapping;
using fm::ros_conv::TfPolicy;
using fm::ros_conv::TfPolicySettings;

namespace {

geometry_msgs::TransformStamped odomToBase(double stamp, double x) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = "odom", t.child_frame_id = "base_link";
  t.header.stamp = ros::Time(stamp);
  t.transform.translation.x = x;
  t.transform.rotation.w = 1.0;
  return t;
}

struct TfPolicyTest : ::testing::Test {
  void SetUp() override {
    ros::Time::init();
    buffer.setUsingDedicatedThread(true);  // as a TransformListener does: lookups with a timeout allowed
    buffer.setTransform(odomToBase(10.0, 1.0), "test");
    buffer.setTransform(odomToBase(11.0, 2.0), "test");
    ros::Time::setNow(ros::Time(11.0));
  }
  TfPolicySettings settings(bool fallback = false) {
    TfPolicySettings s;
    s.timeout = 0.0, s.max_age = 1.0, s.future_tolerance = 0.05, s.fallback_latest = fallback;
    return s;
  }
  tf2_ros::Buffer buffer;
  std::string why;
};

}  // namespace

TEST_F(TfPolicyTest, DataIsPlacedAtItsOwnStamp) {
  TfPolicy tf(buffer, settings());
  const auto t = tf.atStamp("/odom", "base_link", ros::Time(10.5), why);  // tf1-style name accepted
  ASSERT_TRUE(t) << why;
  EXPECT_NEAR(t->translation().x(), 1.5, 1e-9);  // interpolated, not the latest (2.0)
  EXPECT_EQ(tf.counts().placed, 1);
}

TEST_F(TfPolicyTest, OldAndFutureDataAreDroppedAndCounted) {
  TfPolicy tf(buffer, settings());
  ros::Time::setNow(ros::Time(12.0));
  EXPECT_FALSE(tf.atStamp("odom", "base_link", ros::Time(10.5), why));  // 1.5 s old
  EXPECT_NE(why.find("old"), std::string::npos) << why;
  EXPECT_FALSE(tf.atStamp("odom", "base_link", ros::Time(12.5), why));
  EXPECT_NE(why.find("future"), std::string::npos) << why;
  EXPECT_EQ(tf.counts().too_old, 1);
  EXPECT_EQ(tf.counts().future, 1);
  EXPECT_EQ(tf.counts().placed, 0);
}

TEST_F(TfPolicyTest, NoTransformAtTheStampIsDroppedUnlessTheLatestIsAllowed) {
  ros::Time::setNow(ros::Time(11.5));
  TfPolicy strict(buffer, settings());
  EXPECT_FALSE(strict.atStamp("odom", "base_link", ros::Time(11.4), why));  // past the last transform
  EXPECT_FALSE(why.empty());
  EXPECT_EQ(strict.counts().no_transform, 1);
  TfPolicy lenient(buffer, settings(true));
  const auto t = lenient.atStamp("odom", "base_link", ros::Time(11.4), why);
  ASSERT_TRUE(t);
  EXPECT_NEAR(t->translation().x(), 2.0, 1e-9);
  EXPECT_EQ(lenient.counts().latest_used, 1);
  EXPECT_EQ(lenient.counts().placed, 0);
}

TEST_F(TfPolicyTest, LatestPoseIsRefusedWhenStale) {
  TfPolicy tf(buffer, settings());
  ros::Time stamp;
  ASSERT_TRUE(tf.latest("odom", "base_link", why, &stamp)) << why;
  EXPECT_EQ(stamp, ros::Time(11.0));
  ros::Time::setNow(ros::Time(12.5));
  EXPECT_FALSE(tf.latest("odom", "base_link", why));
  EXPECT_NE(why.find("old"), std::string::npos) << why;
  EXPECT_FALSE(tf.latest("odom", "elsewhere", why));
  EXPECT_EQ(tf.counts().too_old, 1);
  EXPECT_EQ(tf.counts().no_transform, 1);
}

TEST_F(TfPolicyTest, StaticChainsAreAlwaysCurrent) {
  geometry_msgs::TransformStamped mount;
  mount.header.frame_id = "base_link", mount.child_frame_id = "camera";
  mount.transform.rotation.w = 1.0;
  mount.transform.translation.z = 0.4;
  buffer.setTransform(mount, "test", true);
  ros::Time::setNow(ros::Time(100.0));
  TfPolicy tf(buffer, settings());
  const auto t = tf.latest("base_link", "camera", why);
  ASSERT_TRUE(t) << why;
  EXPECT_NEAR(t->translation().z(), 0.4, 1e-9);
}

TEST_F(TfPolicyTest, GoalsAreTransformedWithNoAgeRule) {
  TfPolicy tf(buffer, settings());
  ros::Time::setNow(ros::Time(50.0));
  geometry_msgs::PoseStamped goal;
  goal.header.frame_id = "base_link", goal.header.stamp = ros::Time(10.0);
  goal.pose.orientation.w = 1.0;
  const auto in_odom = tf.pose(goal, "odom", why);
  ASSERT_TRUE(in_odom) << why;
  EXPECT_NEAR(in_odom->pose.position.x, 1.0, 1e-9);
}

TEST_F(TfPolicyTest, ReportSaysWhatWasDroppedSinceTheLastReport) {
  TfPolicy tf(buffer, settings());
  diagnostic_updater::DiagnosticStatusWrapper s;
  EXPECT_FALSE(tf.atStamp("odom", "nowhere", ros::Time(11.0), why));
  tf.report(s);
  EXPECT_EQ(s.level, diagnostic_msgs::DiagnosticStatus::ERROR) << s.message;
  EXPECT_TRUE(tf.atStamp("odom", "base_link", ros::Time(11.0), why));
  EXPECT_FALSE(tf.atStamp("odom", "nowhere", ros::Time(11.0), why));
  tf.report(s);
  EXPECT_EQ(s.level, diagnostic_msgs::DiagnosticStatus::WARN) << s.message;
  EXPECT_TRUE(tf.atStamp("odom", "base_link", ros::Time(11.0), why));
  tf.report(s);
  EXPECT_EQ(s.level, diagnostic_msgs::DiagnosticStatus::OK) << s.message;
}

TEST(TfPolicySettingsTest, ReadFromParamsAndValidated) {
  const auto s = fm::ros_conv::readTfPolicy(
      fm::YamlParamSource::fromText("tf_timeout: 0.3\ntf_max_age: 2.0\ntf_fallback_latest: true\n"));
  EXPECT_DOUBLE_EQ(s.timeout, 0.3);
  EXPECT_DOUBLE_EQ(s.max_age, 2.0);
  EXPECT_TRUE(s.fallback_latest);
  EXPECT_THROW(fm::ros_conv::readTfPolicy(fm::YamlParamSource::fromText("tf_timeout: -1.0\n")), fm::SettingsError);
  EXPECT_THROW(fm::ros_conv::readTfPolicy(fm::YamlParamSource::fromText("tf_max_age: 0.0\n")), fm::SettingsError);
}
