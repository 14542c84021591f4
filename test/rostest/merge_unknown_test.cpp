// The merger with unknown initial poses while two simulated robots map: robot2's map placed in robot1's frame as
// their spawn poses say, and TF map -> robot1/map never stalling meanwhile.
#include <gtest/gtest.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fleet_mapping/ros/conversions.h"
#include "rostest_helpers.h"

namespace fm = fleet_mapping;

TEST(MergeUnknownPoses, TheDemoMapsArePlacedAsTheSpawnPosesSayAndTfNeverStalls) {
  ros::NodeHandle nh;
  // robot1 spawns at (1.5, 3.0, 0), robot2 at (10.0, 4.0, pi) (config/worlds/office.yaml): robot2/map in robot1/map.
  const fm::Pose2D truth{8.5, 1.0, M_PI};
  std::optional<fm::Pose2D> placed;
  double last_ref_tf = -1.0, worst_gap = 0.0;  // wall seconds between TF map -> robot1/map messages
  ros::Subscriber tf = nh.subscribe<tf2_msgs::TFMessage>("/tf", 100, [&](const auto& m) {
    for (const auto& t : m->transforms) {
      if (t.header.frame_id != "map") continue;
      if (t.child_frame_id == "robot1/map") {
        const double now = ros::WallTime::now().toSec();
        if (last_ref_tf > 0.0) worst_gap = std::max(worst_gap, now - last_ref_tf);
        last_ref_tf = now;
      }
      if (t.child_frame_id == "robot2/map") placed = fm::ros_conv::toPose2D(t.transform);
    }
  });
  std::string status;
  ros::Subscriber st = nh.subscribe<std_msgs::String>("/map_merge/status", 5, [&](const auto& m) { status = m->data; });
  // Placed once robot1 has driven into room 2 (its route takes ~33 s of simulated time).
  const bool got = fm_rostest::spinUntil([&] { return placed.has_value(); }, 360.0);
  ASSERT_TRUE(got) << "robot2 never placed; status:\n" << status;
  fm_rostest::spinUntil([] { return false; }, 3.0);  // a few more TF messages after the placement
  const double d = std::hypot(placed->x - truth.x, placed->y - truth.y);
  const double yaw = std::abs(std::remainder(placed->yaw - truth.yaw, 2 * M_PI)) * 180.0 / M_PI;
  std::printf("merge_unknown: robot2/map placed at (%.3f, %.3f, %.2f deg): %.3f m, %.2f deg off the spawn poses; "
              "TF map -> robot1/map: longest gap %.2f s (wall)\nstatus:\n%s", placed->x, placed->y,
              placed->yaw * 180.0 / M_PI, d, yaw, worst_gap, status.c_str());
  // A wrong placement is metres or a quarter turn off. The maps themselves are rotated against the world: each final
  // map refined onto config/maps/office.pgm from its spawn pose (six runs) lay 0 to -1.1 deg (robot1) and +1.0 to
  // +2.4 deg (robot2, mapped while turning on the spot: issue 16) off, so the spawn poses place robot2's map up to
  // ~3.5 deg from where its walls meet robot1's; the merger's own error is below 1.4 deg of that (placements 2.0 to
  // 3.75 deg from the spawn poses). Not the 5 cm / 1 deg goal of issue 15 (eval_merging's sim demo measures that).
  EXPECT_LT(d, 0.2);
  EXPECT_LT(yaw, 5.0);
  EXPECT_LT(worst_gap, 1.0) << "the merger's TF stalled";
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "merge_unknown_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
