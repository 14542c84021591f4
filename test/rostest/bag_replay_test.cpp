#include <gtest/gtest.h>
#include <sensor_msgs/Image.h>

#include "rostest_helpers.h"

TEST(BagReplay, ReplayedCloudsBecomeDepthPictures) {
  ros::NodeHandle nh;
  const auto images = fm_rostest::collect<sensor_msgs::Image>(nh, "/robot1/camera/depth/view", 5, 30.0);
  ASSERT_GE(images.size(), 5u) << "the depth view did not publish for the replayed bag";
  const sensor_msgs::Image& img = *images.back();
  EXPECT_EQ(img.header.frame_id, "robot1/camera_depth_optical_frame");
  EXPECT_EQ(img.encoding, "bgr8");
  EXPECT_EQ(img.width, 160u);
  EXPECT_EQ(img.height, 120u);
  size_t lit = 0;  // pixels with a depth return are coloured, the rest black
  for (size_t i = 0; i + 2 < img.data.size(); i += 3) lit += (img.data[i] | img.data[i + 1] | img.data[i + 2]) != 0;
  EXPECT_GT(lit, img.width * img.height / 2) << "most of the recorded view should hold depth";
  EXPECT_GT(images.back()->header.stamp, images.front()->header.stamp);  // the bag's clock runs
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "bag_replay_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
