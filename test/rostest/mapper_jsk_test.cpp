#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>

#include <fstream>

#include "rostest_helpers.h"

TEST(MapperRealBag, JskCloudAndTfLandOnTheGrid) {
  std::string bag;
  ros::NodeHandle("~").getParam("bag", bag);
  if (!std::ifstream(bag)) GTEST_SKIP() << "../shared/data not present (" << bag << ")";
  ros::NodeHandle nh;
  const auto map = fm_rostest::waitFor<nav_msgs::OccupancyGrid>(nh, "/jsk/map", 25.0);
  ASSERT_TRUE(map) << "the recorded cloud never reached the grid";
  EXPECT_EQ(map->header.frame_id, "fleet_map");
  size_t occupied = 0, free = 0;
  for (int8_t v : map->data) occupied += v == 100, free += v >= 0 && v < 50;  // one look: not yet "free"
  std::printf("jsk cloud: %zu occupied and %zu cleared cells at %.2f m\n", occupied, free, map->info.resolution);
  EXPECT_GT(occupied, 20u);
  EXPECT_GT(free, occupied);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "mapper_jsk_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
