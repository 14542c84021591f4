// Infrastructure cameras over time: detections in different cameras joined into objects, and objects tracked
// into the map's changes (added, moved more than 0.5 m and stayed 60 s, gone).
#include <gtest/gtest.h>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/infrastructure/association.h"
#include "fleet_mapping/infrastructure/obstacle_tracker.h"

namespace fi = fleet_mapping::infrastructure;

namespace {

fi::Ray toward(const Eigen::Vector3d& from, const Eigen::Vector3d& target) { return {from, (target - from).normalized()}; }

fi::UprightBox at(double x, double y) {
  fi::UprightBox b;
  b.centre = {x, y, 0.3}, b.size = {0.6, 0.4, 0.6};
  return b;
}

}  // namespace

TEST(Association, RaysThatMeetAreOneObjectOneDetectionPerCamera) {
  EXPECT_NEAR(fi::rayDistance(toward({0, 0, 2}, {1, 0, 0}), toward({2, 0, 2}, {1, 0, 0})), 0.0, 1e-9);
  EXPECT_NEAR(fi::rayDistance({{0, 0, 0}, {1, 0, 0}}, {{0, 1, 0}, {1, 0, 0}}), 1.0, 1e-9) << "parallel";
  EXPECT_NEAR(fi::rayDistance({{0, 0, 0}, {1, 0, 0}}, {{-1, 1, 0}, {-1, 0, 0}}), std::sqrt(2.0), 1e-9)
      << "lines that cross behind both origins: the rays do not meet";
  const Eigen::Vector3d c0(0, 0, 3), c1(8, 0, 3), c2(8, 6, 3), box_a(2, 2, 0.3), box_b(6, 4, 0.3);
  std::vector<fi::Detection> d = {
      {0, "box", toward(c0, box_a)}, {1, "box", toward(c1, box_a)}, {2, "box", toward(c2, box_a)},
      {0, "box", toward(c0, box_b)}, {1, "box", toward(c1, box_b)}, {2, "chair", toward(c2, box_b)},
      {1, "box", toward(c1, box_a + Eigen::Vector3d(0, 0.024, 0.018))},  // a second one in camera 1, 3 cm off
  };
  const auto groups = fi::associate(d, 0.15);
  ASSERT_EQ(groups.size(), 4u);
  EXPECT_EQ(groups[0], (std::vector<int>{0, 1, 2}));  // box a: one detection per camera (the nearer of 1 and 6)
  EXPECT_EQ(groups[1], (std::vector<int>{3, 4}));     // box b; the chair is another class
  EXPECT_EQ(groups[2], (std::vector<int>{5}));
  EXPECT_EQ(groups[3], (std::vector<int>{6}));
}

TEST(ObstacleTracker, AddsMovesAndRemovesAfterTheObjectStayed) {
  fi::TrackerSettings s;
  s.time_threshold = 60.0;
  fi::ObstacleTracker t(s);
  double now = 0.0;
  std::vector<fi::ObstacleChange> c;
  for (; now < 59.0; now += 1.0) ASSERT_TRUE(t.update({{"box", at(2.0 + 0.01 * (int(now) % 3), 2.0)}}, now).empty());
  for (; now <= 61.0 && c.empty(); now += 1.0) c = t.update({{"box", at(2.0, 2.0)}}, now);
  ASSERT_EQ(c.size(), 1u) << "added once it stayed 60 s";
  EXPECT_FALSE(c[0].had_old);
  EXPECT_TRUE(c[0].has_new);
  const int id = c[0].id;
  // A 0.3 m push: not a move.
  for (double end = now + 120.0; now < end; now += 1.0) ASSERT_TRUE(t.update({{"box", at(2.3, 2.0)}}, now).empty());
  // Moved 1.5 m: the map follows 60 s after it came to rest there.
  const double rest = now;
  c.clear();
  for (; now < rest + 70.0 && c.empty(); now += 1.0) c = t.update({{"box", at(3.5, 2.0)}}, now);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_GE(now - 1.0 - rest, 60.0);
  EXPECT_EQ(c[0].id, id);
  EXPECT_TRUE(c[0].had_old && c[0].has_new);
  EXPECT_NEAR(c[0].old_box.centre.x(), 2.0, 1e-9) << "where the map had it";
  EXPECT_NEAR(c[0].new_box.centre.x(), 3.5, 1e-9);
  // No longer seen: out of the map after 60 s.
  const double gone = now;
  c.clear();
  for (; now < gone + 70.0 && c.empty(); now += 1.0) c = t.update({}, now);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_TRUE(c[0].had_old && !c[0].has_new);
  EXPECT_EQ(t.tracks(), 0u);
  s.settle_tolerance = 0.0;
  EXPECT_THROW(s.validate(), fleet_mapping::SettingsError);
}

// Found in the office with cameras: a box 0.7 m from a post of the same class took both estimates in turn and never
// settled. Side-by-side objects of one class are two tracks; when one moves, only it changes.
TEST(ObstacleTracker, TwoBoxesSideBySideAreTwoTracksAndOnlyTheMovedOneChanges) {
  fi::TrackerSettings s;
  s.time_threshold = 5.0;
  fi::ObstacleTracker t(s);
  std::vector<fi::ObstacleChange> added;
  double now = 0.0;
  for (; now <= 6.0; now += 0.5) {  // the box alone first, then the post appears beside it
    const auto c = t.update({{"box", at(2.0, 1.0)}}, now);
    added.insert(added.end(), c.begin(), c.end());
  }
  ASSERT_EQ(added.size(), 1u);
  for (const double end = now + 6.5; now <= end; now += 0.5) {
    const auto c = int(now * 2) % 2 ? t.update({{"box", at(2.0, 1.0)}, {"box", at(1.5, 1.5)}}, now)
                                                   : t.update({{"box", at(1.5, 1.5)}, {"box", at(2.0, 1.0)}}, now);
    added.insert(added.end(), c.begin(), c.end());
  }
  ASSERT_EQ(t.tracks(), 2u);
  ASSERT_EQ(added.size(), 2u) << "the post added too";
  const int box = std::fabs(added[0].new_box.centre.x() - 2.0) < 1e-9 ? added[0].id : added[1].id;
  std::vector<fi::ObstacleChange> moved;
  for (double end = now + 7.0; now < end; now += 0.5) {
    const auto c = t.update({{"box", at(3.8, 3.0)}, {"box", at(1.5, 1.5)}}, now);
    moved.insert(moved.end(), c.begin(), c.end());
  }
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_EQ(moved[0].id, box);
  EXPECT_NEAR(moved[0].old_box.centre.x(), 2.0, 1e-9);
  EXPECT_NEAR(moved[0].new_box.centre.x(), 3.8, 1e-9);
}
