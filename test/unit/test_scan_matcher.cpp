// The mapper's correlative scan matcher on hand-made maps: a corner pins both directions and the rotation, one
// wall pins only across it, too little to match on is refused with its reason, and branch and bound finds what
// scoring every candidate finds.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "fleet_mapping/mapping/scan_matcher.h"
#include "fleet_mapping/mapping/tiled_grid.h"

namespace fm = fleet_mapping::mapping;

namespace {

constexpr double kRes = 0.01;

// Free floor over [0, 2.5]^2 (1 cm cells), walls along y = 2 and (when corner) along x = 2.
fm::TiledGrid room(bool corner) {
  fm::TiledGrid g(kRes);
  for (int y = 0; y < 250; ++y)
    for (int x = 0; x < 250; ++x) g.set(x, y, (y == 200 && x <= 200) || (corner && x == 200 && y <= 200) ? 60 : -40);
  return g;
}

// Points on the walls as seen from (1, 1), then moved by the odometry error (th about the sensor, then d).
std::vector<Eigen::Vector2d> scan(bool corner, double th, const Eigen::Vector2d& d) {
  std::vector<Eigen::Vector2d> pts;
  for (double s = 0.6; s <= 1.95; s += 0.01) {
    pts.emplace_back(s + 0.005, 2.005);
    if (corner) pts.emplace_back(2.005, s + 0.005);
  }
  const Eigen::Vector2d c(1.0, 1.0);
  for (auto& p : pts) p = c + Eigen::Rotation2Dd(th) * (p - c) + d;
  return pts;
}

Eigen::Vector2d corrected(const fm::MatchResult& r, const Eigen::Vector2d& p) {
  return Eigen::Rotation2Dd(r.correction.yaw) * p + Eigen::Vector2d(r.correction.x, r.correction.y);
}

}  // namespace

TEST(ScanMatcher, ACornerPinsBothDirectionsAndTheRotation) {
  fm::ScanMatcher m{fm::MatcherSettings{}};
  const auto pts = scan(true, 1.0 * M_PI / 180.0, {0.03, -0.025});
  const fm::MatchResult r = m.match(pts, {1.0, 1.0}, room(true), 30);
  ASSERT_TRUE(r.ok) << r.why;
  EXPECT_TRUE(r.pinned_x && r.pinned_y);
  EXPECT_NEAR(r.correction.yaw, -1.0 * M_PI / 180.0, 0.15 * M_PI / 180.0);
  for (size_t i = 0; i < pts.size(); ++i) {  // every point back on its wall, within a cell
    const Eigen::Vector2d p = corrected(r, pts[i]);
    EXPECT_LT(std::min(std::abs(p.y() - 2.005), std::abs(p.x() - 2.005)), 0.011) << p.transpose();
  }
}

TEST(ScanMatcher, OneWallPinsOnlyAcrossIt) {
  fm::MatcherSettings s;
  s.prior_weight = 0.0;  // no pull towards odometry: along the wall every shift scores the same
  fm::ScanMatcher m(s);
  const auto pts = scan(false, 0.0, {0.04, 0.02});  // 4 cm along the wall, 2 cm across
  const fm::MatchResult r = m.match(pts, {1.0, 1.0}, room(false), 30);
  ASSERT_TRUE(r.ok) << r.why;
  EXPECT_TRUE(r.pinned_y) << "across the wall";
  EXPECT_FALSE(r.pinned_x) << "along the wall nothing tells where the robot is";
  EXPECT_NEAR(corrected(r, pts[0]).y(), 2.005, 0.011);
  EXPECT_NEAR(corrected(r, pts[0]).x(), pts[0].x(), 0.011) << "an unpinned direction keeps odometry";
}

TEST(ScanMatcher, TooFewPointsOrNoMapAreRefusedWithTheReason) {
  fm::ScanMatcher m{fm::MatcherSettings{}};
  auto pts = scan(true, 0.0, {0.0, 0.0});
  const fm::MatchResult empty_map = m.match(pts, {1.0, 1.0}, fm::TiledGrid(kRes), 30);
  EXPECT_FALSE(empty_map.ok);
  EXPECT_EQ(empty_map.why, "map too sparse here");
  pts.resize(10);
  const fm::MatchResult few = m.match(pts, {1.0, 1.0}, room(true), 30);
  EXPECT_FALSE(few.ok);
  EXPECT_EQ(few.why, "too few scan points");
}

TEST(ScanMatcher, BranchAndBoundFindsWhatScoringEveryCandidateFinds) {
  // The corner room with clutter (short walls of random length and place), scans with noise and random odometry
  // errors over the whole window: every block side gives the exhaustive search's score and correction.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  fm::TiledGrid g = room(true);
  for (int k = 0; k < 12; ++k) {
    const int x = 40 + static_cast<int>(80 * (1 + u(rng))), y = 40 + static_cast<int>(80 * (1 + u(rng)));
    for (int d = 0; d < 30 + static_cast<int>(20 * u(rng)); ++d) g.set(k % 2 ? x + d : x, k % 2 ? y : y + d, 60);
  }
  fm::MatcherSettings exhaustive;
  exhaustive.search_block = 1;
  int compared = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::normal_distribution<double> noise(0.0, 0.004);
    auto pts = scan(true, u(rng) * 2.0 * M_PI / 180.0, {0.08 * u(rng), 0.08 * u(rng)});
    for (auto& p : pts) p += Eigen::Vector2d(noise(rng), noise(rng));
    const fm::MatchResult want = fm::ScanMatcher(exhaustive).match(pts, {1.0, 1.0}, g, 30);
    for (int block : {2, 4, 16, 64}) {
      fm::MatcherSettings s;
      s.search_block = block;
      const fm::MatchResult got = fm::ScanMatcher(s).match(pts, {1.0, 1.0}, g, 30);
      ASSERT_EQ(got.ok, want.ok) << "trial " << trial << ", block " << block << ": " << got.why << " / " << want.why;
      EXPECT_NEAR(got.score, want.score, 1e-12) << "trial " << trial << ", block " << block;
      EXPECT_NEAR(got.correction.x, want.correction.x, 1e-9) << "trial " << trial << ", block " << block;
      EXPECT_NEAR(got.correction.y, want.correction.y, 1e-9) << "trial " << trial << ", block " << block;
      EXPECT_NEAR(got.correction.yaw, want.correction.yaw, 1e-9) << "trial " << trial << ", block " << block;
      compared += want.ok;
    }
  }
  EXPECT_GE(compared, 60) << "most scans should match at all";
}
