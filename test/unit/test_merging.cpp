// The merging core on real maps from ../shared/data (skipped when absent) and on hand-made grids.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <opencv2/imgproc.hpp>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/common/map_file.h"
#include "fleet_mapping/eval/merge_cases.h"
#include "fleet_mapping/common/pose_lift.h"
#include "fleet_mapping/merging/correlative_search.h"
#include "fleet_mapping/merging/grid_composer.h"
#include "fleet_mapping/merging/grid_image.h"
#include "fleet_mapping/merging/merging_pipeline.h"
#include "fleet_mapping/merging/transform_graph.h"
#include "fleet_mapping/merging/wall_agreement.h"

namespace fm = fleet_mapping;
namespace mg = fleet_mapping::merging;

namespace {

constexpr double kDeg = M_PI / 180.0;

std::string data(const std::string& rel) { return std::string(FM_SOURCE_DIR) + "/../shared/data/maps/" + rel; }

#define REQUIRE_DATA(path) \
  if (!std::ifstream(path)) GTEST_SKIP() << "../shared/data not present (" << path << ")"

fm::OccupancyGridData willow() { return fm::eval::loadImageMap(data("willow/navigation_stage_willow-full-0.05.pgm"), 0.05); }

fm::OccupancyGridData filled(int w, int h, int8_t v, double res = 0.05) {
  fm::OccupancyGridData g;
  g.width = w, g.height = h, g.resolution = res;
  g.data.assign(static_cast<size_t>(w) * h, v);
  return g;
}

// Estimated b-in-a pose of a two-grid pipeline, with its errors against the case's truth.
struct Estimate {
  bool merged;
  double rotation, translation_cells;
  std::string reason;
};

Estimate estimate(const fm::eval::MergeCase& c, const mg::MergeSettings& s = {}) {
  mg::MergingPipeline p(s);
  p.feed({c.a, c.b});
  Estimate e{p.estimateTransforms(0), 0.0, 0.0, p.results()[1].reason};
  double t = 0.0;
  fm::eval::poseError(c, p.results()[1].global_T_grid, e.rotation, t);
  e.translation_cells = t / c.a.resolution;
  return e;
}

}  // namespace

TEST(Merging, RotatedCropsOfARealMapAreMergedWithinHalfADegreeAndTwoCells) {
  REQUIRE_DATA(data("willow/navigation_stage_willow-full-0.05.pgm"));
  const auto source = willow();
  for (const double deg : {0.0, 75.0, 180.0}) {
    const Estimate e = estimate(fm::eval::cropCase("willow", source, 0.35, deg * kDeg));
    ASSERT_TRUE(e.merged) << deg << " deg: " << e.reason;
    EXPECT_LT(e.rotation, 0.5 * kDeg) << deg;
    EXPECT_LT(e.translation_cells, 2.0) << deg;
  }
}

TEST(Merging, KnownPosesComposeExactlyWithinOneCell) {
  REQUIRE_DATA(data("willow/navigation_stage_willow-full-0.05.pgm"));
  const auto c = fm::eval::cropCase("willow", willow(), 0.35, 40 * kDeg);
  mg::MergingPipeline p{mg::MergeSettings{}};
  p.feed({c.a, c.b});
  p.setTransforms({fm::Pose2D{}, c.a_T_b});
  const fm::OccupancyGridData merged = p.composeGrids();
  // Wall cells of the merged map lie within one cell of a wall of the source (a's frame = source frame);
  // b was re-gridded rotated (nearest cell) before and is rotated back now, so a few may be off by two.
  const fm::OccupancyGridData truth = mg::cropToKnown(willow(), 0);
  cv::Mat walls = (mg::cellImage(truth) >= 50) & (mg::cellImage(truth) != mg::kUnknownCell), near, near2;
  cv::dilate(walls, near, cv::Mat::ones(3, 3, CV_8U));
  cv::dilate(walls, near2, cv::Mat::ones(5, 5, CV_8U));
  int checked = 0, off = 0, off2 = 0;
  for (int y = 0; y < merged.height; ++y)
    for (int x = 0; x < merged.width; ++x) {
      if (merged.at(x, y) < 50) continue;
      const Eigen::Vector2d p_w = merged.origin + merged.resolution * Eigen::Vector2d(x + 0.5, y + 0.5);
      // (clamped: the map's known area reaches its edge, and a centre there may round one cell out)
      const int tx = std::clamp(static_cast<int>(std::floor((p_w.x() - truth.origin.x()) / truth.resolution)), 0, truth.width - 1);
      const int ty = std::clamp(static_cast<int>(std::floor((p_w.y() - truth.origin.y()) / truth.resolution)), 0, truth.height - 1);
      ++checked;
      off += !truth.inside(tx, ty) || !near.at<uint8_t>(ty, tx);
      off2 += !truth.inside(tx, ty) || !near2.at<uint8_t>(ty, tx);
    }
  EXPECT_GT(checked, 1000);
  EXPECT_LE(off, checked / 1000) << off << " of " << checked << " wall cells more than a cell off";
  EXPECT_EQ(off2, 0);
}

TEST(Merging, AScaledGridIsRefusedNotMergedAtAWrongScale) {
  REQUIRE_DATA(data("willow/navigation_stage_willow-full-0.05.pgm"));
  auto c = fm::eval::cropCase("willow", willow(), 0.35, 20 * kDeg);
  cv::Mat scaled;  // b's picture shrunk by 15 % but labelled with the same resolution: not the same building scale
  cv::resize(mg::cellImage(c.b), scaled, cv::Size(), 0.85, 0.85, cv::INTER_NEAREST);
  c.b = mg::gridFromCellImage(scaled, c.b.resolution, c.b.origin);
  const Estimate e = estimate(c);
  EXPECT_FALSE(e.merged);
  EXPECT_NE(e.reason.find("scale"), std::string::npos) << e.reason;
}

// An image map whose resolution is a guess (6 % off): refused by default, placed with max_scale_estimate at the
// scale its walls say, and composed there (b's centre where the truth puts it).
TEST(Merging, AGridOfUncertainResolutionIsPlacedAtItsEstimatedScale) {
  REQUIRE_DATA(data("willow/navigation_stage_willow-full-0.05.pgm"));
  auto c = fm::eval::cropCase("willow", willow(), 0.35, 20 * kDeg);
  const Eigen::Vector2d centre = c.b.origin + 0.5 * c.b.resolution * Eigen::Vector2d(c.b.width, c.b.height);
  const Eigen::Vector2d truth = fm::transformPoint(c.a_T_b, centre);  // b's centre in a's frame
  cv::Mat grown;  // b's picture 6 % larger, labelled with the same resolution: its metres are 1 / 1.06 of a's
  cv::resize(mg::cellImage(c.b), grown, cv::Size(), 1.06, 1.06, cv::INTER_NEAREST);
  c.b = mg::gridFromCellImage(grown, c.b.resolution, c.b.origin);
  EXPECT_FALSE(estimate(c).merged) << "a 6 % scale is refused by default";
  mg::MergeSettings s;
  s.max_scale_estimate = 0.1;
  mg::MergingPipeline p(s);
  p.feed({c.a, c.b});
  ASSERT_TRUE(p.estimateTransforms(0)) << p.results()[1].reason;
  const mg::GridResult& r = p.results()[1];
  EXPECT_NEAR(r.scale, 1.0 / 1.06, 0.005);
  EXPECT_NEAR(r.global_T_grid.yaw, 20 * kDeg, 0.5 * kDeg);
  // b's centre pixel, now 1.06 times as far from b's origin, lands where the truth puts the original centre.
  const Eigen::Vector2d grown_centre = c.b.origin + 1.06 * (centre - c.b.origin);
  const Eigen::Vector2d placed = fm::transformPoint(r.global_T_grid, r.scale * grown_centre);
  EXPECT_LT((placed - truth).norm(), 2.0 * c.a.resolution) << placed.transpose() << " vs " << truth.transpose();
  const fm::OccupancyGridData merged = p.composeGrids();
  EXPECT_FALSE(merged.data.empty());
  // Rooted at b instead, a is placed through the pair's inverse: at scale 1.06, a's point where b's grown frame has it.
  ASSERT_TRUE(p.estimateTransforms(1));
  const mg::GridResult& ra = p.results()[0];
  EXPECT_NEAR(ra.scale, 1.06, 0.006);
  const Eigen::Vector2d in_grown_b = c.b.origin + 1.06 * (centre - c.b.origin);
  EXPECT_LT((fm::transformPoint(ra.global_T_grid, ra.scale * truth) - in_grown_b).norm(), 2.0 * 1.06 * c.a.resolution);
}

TEST(Merging, GridsOfAnotherResolutionAreResampled) {
  REQUIRE_DATA(data("willow/navigation_stage_willow-full-0.05.pgm"));
  auto c = fm::eval::cropCase("willow", willow(), 0.35, 30 * kDeg);
  c.b = mg::resampled(c.b, 0.025);  // twice as fine: the pipeline brings it back to a's 0.05 m
  const Estimate e = estimate(c);
  ASSERT_TRUE(e.merged) << e.reason;
  EXPECT_LT(e.rotation, 0.5 * kDeg);
  EXPECT_LT(e.translation_cells, 2.0);
}

TEST(Merging, FineGridsAreMatchedOnAMaxPooledCopy) {
  REQUIRE_DATA(data("willow/navigation_stage_willow-full-0.05.pgm"));
  auto c = fm::eval::cropCase("willow", willow(), 0.35, 50 * kDeg);
  c.a = mg::resampled(c.a, 0.0125), c.b = mg::resampled(c.b, 0.0125);  // 1.25 cm cells, walls 4 cells thick
  const Estimate e = estimate(c);
  ASSERT_TRUE(e.merged) << e.reason;
  EXPECT_LT(e.rotation, 0.5 * kDeg);
  EXPECT_LT(e.translation_cells * 0.0125, 0.05);  // within a cell of the matched (pooled 2.5 cm) grid's double
}

TEST(GridImage, MaxPoolingKeepsWallsAndUnknownOnlyWhereNothingIsKnown) {
  fm::OccupancyGridData g = filled(4, 2, -1);
  g.data = {0, -1, -1, -1, 100, 0, -1, -1};
  const auto p = mg::maxPooled(g, 2);
  ASSERT_EQ(p.width, 2);
  ASSERT_EQ(p.height, 1);
  EXPECT_DOUBLE_EQ(p.resolution, 0.1);
  EXPECT_EQ(p.at(0, 0), 100);  // a wall in the block
  EXPECT_EQ(p.at(1, 0), -1);   // nothing known
}

TEST(GridImage, ResamplingFiveTimesCoarserKeepsAOneCellWall) {
  fm::OccupancyGridData g = filled(100, 100, 0);  // 1 cm cells, free, a wall one cell thick at column 36
  g.resolution = 0.01;
  for (int y = 0; y < g.height; ++y) g.data[static_cast<size_t>(y) * g.width + 36] = 100;
  const auto r = mg::resampled(g, 0.05);
  ASSERT_EQ(r.width, 20);
  for (int y = 0; y < r.height; ++y) {
    EXPECT_EQ(r.at(7, y), 100) << "row " << y;  // 36 cm falls in the 35-40 cm cell (whose nearest sample is 37 cm)
    EXPECT_EQ(r.at(8, y), 0);
  }
}

TEST(Merging, ThreeGridsChainThroughTheSpanningTree) {
  REQUIRE_DATA(data("willow/navigation_stage_willow-full-0.05.pgm"));
  const auto known = mg::cropToKnown(willow(), 0);
  // Three overlapping vertical strips: 0-1 and 1-2 overlap, 0-2 do not.
  auto strip = [&](int x0, int w) {
    fm::OccupancyGridData s = known;
    s.width = w, s.origin.x() += x0 * s.resolution;
    s.data.clear();
    for (int y = 0; y < known.height; ++y)
      for (int x = x0; x < x0 + w; ++x) s.data.push_back(known.at(x, y));
    return s;
  };
  const int w = known.width * 4 / 10;
  mg::MergingPipeline p{mg::MergeSettings{}};
  p.feed({strip(0, w), strip(known.width * 3 / 10, w), strip(known.width - w, w)});
  ASSERT_TRUE(p.estimateTransforms(0));
  EXPECT_EQ(p.mergedCount(), 3u);
  for (const auto& r : p.results()) {  // each strip's frame is the source frame: identity
    EXPECT_NEAR(r.global_T_grid.x, 0.0, 0.1) << r.reason;
    EXPECT_NEAR(r.global_T_grid.y, 0.0, 0.1) << r.reason;
    EXPECT_NEAR(r.global_T_grid.yaw, 0.0, 0.5 * kDeg) << r.reason;
  }
}

// Online use (ids): fed again unchanged nothing is estimated again; a grid that grew keeps its placed pairs while the
// walls still agree; one whose walls now cross the other's rooms is estimated again and refused.
TEST(Merging, FedAgainItReusesPairsKeepsAgreeingOnesAndDropsContradictedOnes) {
  REQUIRE_DATA(data("willow/navigation_stage_willow-full-0.05.pgm"));
  const auto known = mg::cropToKnown(willow(), 0);
  const int W = known.width;
  auto strip = [&](int x0, int w) { return fm::cropGrid(known, x0, 0, w, known.height); };
  const std::vector<std::string> ids = {"robot1", "robot2"};
  mg::MergeSettings held;
  held.confirm_first_placement = true;
  mg::MergingPipeline p{held};
  p.feed({strip(0, W * 6 / 10), strip(W * 4 / 10, W * 5 / 10)}, ids);
  EXPECT_FALSE(p.estimateTransforms(0)) << "a first placement is held until found again";
  EXPECT_NE(p.results()[1].reason.find("held until found again"), std::string::npos) << p.results()[1].reason;
  EXPECT_EQ(p.reusedPairs(), 0u);
  p.feed({strip(0, W * 6 / 10), strip(W * 4 / 10, W * 5 / 10)}, ids);  // unchanged: no more evidence is coming
  ASSERT_TRUE(p.estimateTransforms(0)) << p.results()[1].reason;
  EXPECT_EQ(p.reusedPairs(), 1u);
  p.feed({strip(0, W * 6 / 10), strip(W * 4 / 10, W * 6 / 10)}, ids);  // robot2's map grew by 10 % of W
  ASSERT_TRUE(p.estimateTransforms(0));
  EXPECT_EQ(p.keptPairs(), 1u);
  EXPECT_NEAR(p.results()[1].global_T_grid.x, 0.0, 0.1);
  EXPECT_NEAR(p.results()[1].global_T_grid.yaw, 0.0, 0.5 * kDeg);
  fm::OccupancyGridData crossed = strip(W * 4 / 10, W * 6 / 10);
  for (int y = 6; y < crossed.height; y += 10)  // walls across its rooms: the kept transform no longer agrees
    for (int x = 0; x < crossed.width; ++x)
      if (crossed.at(x, y) == 0) crossed.data[static_cast<size_t>(y) * crossed.width + x] = 100;
  p.feed({strip(0, W * 6 / 10), crossed}, ids);
  p.estimateTransforms(0);
  EXPECT_EQ(p.keptPairs(), 0u);
  EXPECT_FALSE(p.results()[1].merged) << p.results()[1].reason;
}

// Online, small early maps fit in more than one place (quick runs q19f, q19g, q20g and q20h placed robot2 turned
// round: the office's partition and door, seen from both rooms, agree with themselves so), and a placement is kept:
// a first placement is taken only when found again at the same place once its overlap grew by confirm_growth, in
// confirm_finds estimates in a row on maps whose walls stopped growing, or on grids that stopped changing. robot2's
// strip grows into robot1's; a grid whose frame moved 2 m (found elsewhere) starts over.
TEST(Merging, OnlineAFirstPlacementIsTakenWhenFoundAgainWithMoreOverlap) {
  REQUIRE_DATA(data("willow/navigation_stage_willow-full-0.05.pgm"));
  const auto known = mg::cropToKnown(willow(), 0);
  const int W = known.width;
  auto strip = [&](int x0, int x1) { return fm::cropGrid(known, x0, 0, x1 - x0, known.height); };
  auto moved = [&](int x0, int x1) {  // its frame 2 m along x
    fm::OccupancyGridData g = strip(x0, x1);
    g.origin.x() += 2.0;
    return g;
  };
  const std::vector<std::string> ids = {"robot1", "robot2"};
  const fm::OccupancyGridData first = strip(0, W / 2);
  mg::MergeSettings held;  // off by default (see merge_settings.h)
  held.confirm_first_placement = true;
  mg::MergingPipeline p{held};
  auto placed = [&](const fm::OccupancyGridData& second) {
    p.feed({first, second}, ids);
    return p.estimateTransforms(0);
  };
  const int end = W * 8 / 10;
  EXPECT_FALSE(placed(strip(W * 4 / 10, end))) << "found once";
  EXPECT_FALSE(placed(strip(W * 4 / 10 - 3, end))) << "found again, the overlap barely grew: " << p.results()[1].reason;
  EXPECT_FALSE(placed(moved(W * 33 / 100, end))) << "found elsewhere with 1.7x the overlap: " << p.results()[1].reason;
  EXPECT_NE(p.results()[1].reason.find("held until found again"), std::string::npos) << p.results()[1].reason;
  ASSERT_TRUE(placed(moved(W * 22 / 100, end))) << "found there again with more overlap: " << p.results()[1].reason;
  EXPECT_NEAR(p.results()[1].global_T_grid.x, -2.0, 0.1);
  EXPECT_NEAR(p.results()[1].global_T_grid.yaw, 0.0, 0.5 * kDeg);
  mg::MergingPipeline still{held};  // robots standing still: maps that change by a cell each time
  const int finds = held.confirm_finds;
  for (int k = 0; k <= finds; ++k) {
    fm::OccupancyGridData second = strip(W * 4 / 10, end);
    second.data[static_cast<size_t>(k)] = 100;
    still.feed({first, second}, ids);
    EXPECT_EQ(still.estimateTransforms(0), k == finds) << k << ": " << still.results()[1].reason;
  }
  mg::MergeSettings off;
  off.confirm_first_placement = false;
  mg::MergingPipeline at_once{off};
  at_once.feed({first, strip(W * 4 / 10, end)}, ids);
  EXPECT_TRUE(at_once.estimateTransforms(0)) << at_once.results()[1].reason;
}

// The cycle check: a third strip that overlaps both others, with walls drawn across the rooms of the part only the
// first strip shares. Its pair with the second is right and confident, so the spanning tree places it from there;
// placed so, it contradicts the first strip and is left out (merged without the check).
TEST(Merging, APlacementThatContradictsAnotherPlacedGridIsLeftOut) {
  REQUIRE_DATA(data("willow/navigation_stage_willow-full-0.05.pgm"));
  const auto known = mg::cropToKnown(willow(), 0);
  const int W = known.width;
  auto strip = [&](int x0, int w) { return fm::cropGrid(known, x0, 0, w, known.height); };
  fm::OccupancyGridData third = strip(W / 4, W / 2);
  for (int y = 6; y < third.height; y += 10)  // a wall every 0.5 m across the free cells of its first 15 % of W
    for (int x = 0; x < W * 15 / 100; ++x)
      if (third.at(x, y) == 0) third.data[static_cast<size_t>(y) * third.width + x] = 100;
  mg::MergingPipeline p{mg::MergeSettings{}};
  p.feed({strip(0, W * 6 / 10), strip(W * 4 / 10, W * 6 / 10), third});
  ASSERT_TRUE(p.estimateTransforms(0));
  ASSERT_TRUE(p.results()[1].merged) << p.results()[1].reason;
  for (const auto& pr : p.pairs()) {
    if (pr.i == 1 && pr.j == 2) {
      EXPECT_TRUE(pr.estimate.ok) << "the third strip's pair with the second: " << pr.estimate.reason;
    }
    if (pr.i == 0 && pr.j == 2) {
      EXPECT_FALSE(pr.estimate.ok) << "its pair with the first should be refused already";
    }
  }
  EXPECT_FALSE(p.results()[2].merged) << p.results()[2].reason;
  EXPECT_NE(p.results()[2].reason.find("contradicts grid 0"), std::string::npos) << p.results()[2].reason;
}

// Accepted once, a placement stays unless new evidence contradicts it (run 4 of the fleet demo: robot3, placed
// nearly right from robot2, was moved 17.6 m by a later, more confident but wrong match with robot1). The third
// strip, placed from the second, grows beyond its right edge by a copy of the first strip's left part: a confident
// match with the first strip that puts it elsewhere, which nothing at its kept place contradicts. It stays; once its
// own walls cross the second strip's rooms at the kept place, that placement no longer holds and it is placed again.
TEST(Merging, APlacementAcceptedOnceStaysUntilTheWallsContradictIt) {
  REQUIRE_DATA(data("willow/navigation_stage_willow-full-0.05.pgm"));
  const auto known = mg::cropToKnown(willow(), 0);
  const int W = known.width, H = known.height;
  auto strip = [&](int x0, int w) { return fm::cropGrid(known, x0, 0, w, H); };
  const std::vector<std::string> ids = {"robot1", "robot2", "robot3"};
  const fm::OccupancyGridData first = strip(0, W * 4 / 10), second = strip(W * 3 / 10, W * 4 / 10);
  const fm::OccupancyGridData third = strip(W * 6 / 10, W * 4 / 10);
  mg::MergingPipeline p{mg::MergeSettings{}};
  auto settled = [&](const std::vector<fm::OccupancyGridData>& grids) {  // fed twice: a first placement confirmed
    p.feed(grids, ids);
    p.estimateTransforms(0);
    p.feed(grids, ids);
    return p.estimateTransforms(0);
  };
  ASSERT_TRUE(settled({first, second, third}));
  ASSERT_TRUE(p.results()[2].merged) << p.results()[2].reason;
  ASSERT_NEAR(p.results()[2].global_T_grid.x, 0.0, 0.1) << p.results()[2].reason;
  const int copy = W * 28 / 100;  // the first strip's columns [0, copy) again, right of the third strip
  fm::OccupancyGridData grown = third;
  grown.width = third.width + copy;
  grown.data.assign(static_cast<size_t>(grown.width) * H, -1);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < grown.width; ++x)
      grown.data[static_cast<size_t>(y) * grown.width + x] = x < third.width ? third.at(x, y) : first.at(x - third.width, y);
  p.feed({first, second, grown}, ids);
  ASSERT_TRUE(p.estimateTransforms(0));
  bool tempting = false;  // the first strip's pair with the grown one: confident and elsewhere
  for (const auto& pr : p.pairs())
    if (pr.i == 0 && pr.j == 2) tempting = pr.estimate.reason.find("kept") != std::string::npos;
  EXPECT_TRUE(tempting) << "the copied part should give a confident match that the kept placement refuses";
  EXPECT_TRUE(p.results()[2].merged) << p.results()[2].reason;
  EXPECT_NEAR(p.results()[2].global_T_grid.x, 0.0, 0.1) << p.results()[2].reason;
  EXPECT_NEAR(p.results()[2].global_T_grid.yaw, 0.0, 0.5 * kDeg) << p.results()[2].reason;
  fm::OccupancyGridData crossed = grown;
  for (int y = 6; y < H; y += 10)  // walls across the rooms it shares with the second strip
    for (int x = 0; x < W / 10; ++x)
      if (crossed.at(x, y) == 0) crossed.data[static_cast<size_t>(y) * crossed.width + x] = 100;
  settled({first, second, crossed});
  EXPECT_TRUE(p.results()[2].merged) << p.results()[2].reason;
  EXPECT_GT(std::abs(p.results()[2].global_T_grid.x), 1.0) << "contradicted, the kept placement should give way";
}

// Two maps of one place that disagree (the second has walls across the first's rooms, as after a refit or a
// wrong map): the features still match, but the walls landing in the other's open space refuse the pair.
TEST(Merging, MapsWhoseWallsCrossTheOthersRoomsAreRefused) {
  REQUIRE_DATA(data("willow/navigation_stage_willow-full-0.05.pgm"));
  fm::eval::MergeCase c = fm::eval::cropCase("willow", willow(), 0.5, 0.0);
  ASSERT_TRUE(estimate(c).merged) << "the crops as they are: " << estimate(c).reason;
  for (int y = 6; y < c.b.height; y += 10)  // a wall every 0.5 m across b's free space
    for (int x = 0; x < c.b.width; ++x)
      if (c.b.data[static_cast<size_t>(y) * c.b.width + x] == 0) c.b.data[static_cast<size_t>(y) * c.b.width + x] = 100;
  const Estimate e = estimate(c);
  EXPECT_FALSE(e.merged) << "merged although its walls cross the other's rooms";
  EXPECT_NE(e.reason.find("open space"), std::string::npos) << e.reason;
}

// fr079's freeform crops (crops of one real map, white outside what was mapped): each crop's walls land in the
// other's filled-in white, far from its walls, which is no evidence against the match; within evidence_range of
// the other's walls the crops agree. Placed at the offset of their identical pixels.
TEST(Merging, WallsLandingInAFilledInOutsideDoNotRefuseAMatch) {
  REQUIRE_DATA(data("radish_crops/fr079_freeform_crop3.jpg"));
  const auto pairs = fm::eval::realPairs(data(""), "radish/fr079_freeform_crop3_4");
  ASSERT_EQ(pairs.size(), 1u);
  const auto c = pairs.begin();
  ASSERT_TRUE(c->has_truth) << "no identical-pixel offset found";
  const Estimate e = estimate(*c);
  EXPECT_TRUE(e.merged) << e.reason;
  EXPECT_LE(e.rotation, 0.5 * kDeg);
  EXPECT_LE(e.translation_cells, 2.0);
  mg::MergeSettings anywhere;
  anywhere.evidence_range = 0.0;  // every wall in the other's open space counts: 43 % conflict
  const Estimate old = estimate(*c, anywhere);
  EXPECT_FALSE(old.merged);
  EXPECT_NE(old.reason.find("open space"), std::string::npos) << old.reason;
}

// The pipeline's view of a case's grids: cropped to what is known, as cell images (5 cm maps: no pooling).
struct CellPair {
  fm::OccupancyGridData a, b;
  cv::Mat ca, cb;
};
CellPair cellPair(const fm::eval::MergeCase& c) {
  CellPair p{mg::cropToKnown(c.a, 32), mg::cropToKnown(c.b, 32), {}, {}};
  p.ca = mg::cellImage(p.a), p.cb = mg::cellImage(p.b);
  return p;
}
// How far (cells) a pixel transform b -> a puts b's centre from where the case's truth puts it, and its yaw error.
void pixelError(const fm::eval::MergeCase& c, const CellPair& p, const cv::Matx23d& T, double& cells, double& deg) {
  const double r = p.a.resolution;
  const Eigen::Vector2d q(0.5 * p.b.width, 0.5 * p.b.height);
  const Eigen::Vector2d truth = (fm::transformPoint(c.a_T_b, p.b.origin + r * (q + Eigen::Vector2d(0.5, 0.5))) - p.a.origin) / r -
                                Eigen::Vector2d(0.5, 0.5);
  cells = (Eigen::Vector2d(T(0, 0) * q.x() + T(0, 1) * q.y() + T(0, 2), T(1, 0) * q.x() + T(1, 1) * q.y() + T(1, 2)) - truth).norm();
  deg = std::abs(std::remainder(std::atan2(T(1, 0), T(0, 0)) - c.a_T_b.yaw, 2 * M_PI)) / kDeg;
}

// The correlative search (no keypoints) finds a rotated crop pair of a real map; refined, it is on the truth.
TEST(CorrelativeSearch, FindsARotatedCropPairAndTheRefinementPutsItOnTheTruth) {
  REQUIRE_DATA(data("willow/navigation_stage_willow-full-0.05.pgm"));
  const auto c = fm::eval::cropCase("willow", willow(), 0.35, 150 * kDeg);
  const CellPair p = cellPair(c);
  const auto hyps = mg::correlativeSearch(p.ca, p.cb, p.a.resolution);
  ASSERT_FALSE(hyps.empty());
  double cells = 0, deg = 0;
  pixelError(c, p, hyps.front().j_to_i, cells, deg);
  EXPECT_LE(deg, 2.5) << "the best hypothesis is another place";
  EXPECT_LE(cells, 6.0);
  // Moved off by 1.5 deg (about where b's centre lands) and (3, -2) cells, the refinement brings it back.
  const cv::Matx23d& T = hyps.front().j_to_i;
  const double cx = T(0, 0) * 0.5 * p.b.width + T(0, 1) * 0.5 * p.b.height + T(0, 2);
  const double cy = T(1, 0) * 0.5 * p.b.width + T(1, 1) * 0.5 * p.b.height + T(1, 2);
  const double d = 1.5 * kDeg, cs = std::cos(d), sn = std::sin(d);
  const cv::Matx33d R(cs, -sn, cx - cs * cx + sn * cy + 3.0, sn, cs, cy - sn * cx - cs * cy - 2.0, 0, 0, 1);
  const cv::Matx33d off = R * cv::Matx33d(T(0, 0), T(0, 1), T(0, 2), T(1, 0), T(1, 1), T(1, 2), 0, 0, 1);
  pixelError(c, p, mg::refineAlignment(p.ca, p.cb, cv::Matx23d(off.val), 50), cells, deg);
  EXPECT_LE(deg, 0.5);
  EXPECT_LE(cells, 2.0);
}

// searchPair places a pair by the search alone when one place agrees, and refuses it when two places agree about
// as well (a room that fits two identical rooms of the other map).
TEST(CorrelativeSearch, OnePlaceThatAgreesIsAcceptedTwoAreAmbiguous) {
  REQUIRE_DATA(data("willow/navigation_stage_willow-full-0.05.pgm"));
  const auto c = fm::eval::cropCase("willow", willow(), 0.35, 150 * kDeg);
  const CellPair p = cellPair(c);
  const mg::MergeSettings s;
  const mg::PairEstimate e = mg::searchPair(p.ca, p.cb, p.a.resolution, s, 3, 20);
  ASSERT_TRUE(e.ok) << e.reason;
  double cells = 0, deg = 0;
  pixelError(c, p, e.j_to_i, cells, deg);
  EXPECT_LE(deg, 0.5);
  EXPECT_LE(cells, 2.0);
  // Two copies of one walled room side by side in i, the room alone in j: it fits either copy.
  cv::Mat room(60, 80, CV_8U, cv::Scalar(0));
  cv::rectangle(room, cv::Rect(5, 5, 70, 50), cv::Scalar(100), 1);
  cv::rectangle(room, cv::Rect(20, 5, 1, 40), cv::Scalar(100), cv::FILLED);  // an inner wall: no symmetry of its own
  cv::Mat twice(60, 160, CV_8U, cv::Scalar(0));
  room.copyTo(twice(cv::Rect(0, 0, 80, 60))), room.copyTo(twice(cv::Rect(80, 0, 80, 60)));
  mg::MergeSettings small = s;
  small.min_overlap_walls = 10;
  const mg::PairEstimate two = mg::searchPair(twice, room, 0.05, small, 1, 20);
  EXPECT_FALSE(two.ok) << two.reason;
  EXPECT_NE(two.reason.find("ambiguous"), std::string::npos) << two.reason;
  cv::Mat once(60, 160, CV_8U, cv::Scalar(0));
  room.copyTo(once(cv::Rect(0, 0, 80, 60)));
  const mg::PairEstimate one = mg::searchPair(once, room, 0.05, small, 1, 20);
  EXPECT_TRUE(one.ok) << one.reason;
  EXPECT_NEAR(one.j_to_i(0, 2), 0.0, 1.0);
  EXPECT_NEAR(one.j_to_i(1, 2), 0.0, 1.0);
}

// A map of a changed building (furniture in j that i has not got: walls in i's open space, more than a strict
// match allows) is placed when that place stands out, and refused when another place fits it as well.
TEST(CorrelativeSearch, AChangedMapIsPlacedWhenItsPlaceStandsOutNotWhenAnotherFitsAsWell) {
  cv::Mat room(60, 80, CV_8U, cv::Scalar(0));
  cv::rectangle(room, cv::Rect(5, 5, 70, 50), cv::Scalar(100), 1);
  cv::rectangle(room, cv::Rect(20, 5, 1, 40), cv::Scalar(100), cv::FILLED);
  cv::rectangle(room, cv::Rect(60, 40, 15, 1), cv::Scalar(100), cv::FILLED);  // and one stub: no half-turn fits
  cv::Mat furnished = room.clone();
  cv::rectangle(furnished, cv::Rect(40, 18, 18, 18), cv::Scalar(100), 1);  // a cabinet i never saw
  cv::Mat once(60, 160, CV_8U, cv::Scalar(0)), twice(60, 160, CV_8U, cv::Scalar(0));
  room.copyTo(once(cv::Rect(0, 0, 80, 60)));
  room.copyTo(twice(cv::Rect(0, 0, 80, 60))), room.copyTo(twice(cv::Rect(80, 0, 80, 60)));
  mg::MergeSettings s;
  s.min_overlap_walls = 10;
  const mg::PairEstimate one = mg::searchPair(once, furnished, 0.05, s, 1, 20);
  ASSERT_TRUE(one.ok) << one.reason;
  EXPECT_NE(one.reason.find("standing out"), std::string::npos) << one.reason;  // not the strict rule
  EXPECT_GT(one.conflict, s.weak_max_conflict);
  EXPECT_NEAR(one.j_to_i(0, 2), 0.0, 1.0);
  EXPECT_NEAR(one.j_to_i(1, 2), 0.0, 1.0);
  const mg::PairEstimate two = mg::searchPair(twice, furnished, 0.05, s, 1, 20);
  EXPECT_FALSE(two.ok) << two.reason;
}

// olin_ac109 (two runs, a door and a box moved): ORB finds too few inliers (confidence 0.43); the search places it
// where ORB's own weak estimate put it (-3.3 deg, 0.16 m), with more walls in the other's open space than a strict
// match allows.
TEST(Merging, TwoRunsOfAChangedRoomArePlacedByTheSearchWhereTheirWallsAgree) {
  REQUIRE_DATA(data("olin_ac109/ac109_2.yaml"));
  mg::MergingPipeline p{mg::MergeSettings{}};
  p.feed({fm::loadMapFile(data("olin_ac109/ac109_1.yaml")), fm::loadMapFile(data("olin_ac109/ac109_2.yaml"))});
  ASSERT_TRUE(p.estimateTransforms(0)) << p.results()[1].reason;
  ASSERT_EQ(p.pairs().size(), 1u);
  EXPECT_NE(p.pairs()[0].estimate.reason.find("standing out"), std::string::npos) << p.pairs()[0].estimate.reason;
  const fm::Pose2D& t = p.results()[1].global_T_grid;
  EXPECT_NEAR(t.yaw / kDeg, -3.3, 1.5);
  EXPECT_LT(std::hypot(t.x + 0.04, t.y - 0.16), 0.2);
}

// Online (ids) a first placement is hard to undo (it is kept), so the changed-building rule needs more overlap for
// it: the quick fleet demo's robot2, placed 7 m / 92 deg off by that rule from small early maps (201 walls of
// overlap, 200 the least), stayed there. The two runs of a changed room (1102 walls) are placed online at twice the
// usual overlap (800), refused at six times (1200), and not at all with the rule off for first placements (the
// default: at 2x merge_unknown.test placed robot2 turned round, though first placements are held).
TEST(Merging, OnlineAFirstPlacementByTheChangedBuildingRuleNeedsMoreOverlap) {
  REQUIRE_DATA(data("olin_ac109/ac109_2.yaml"));
  const std::vector<fm::OccupancyGridData> maps = {fm::loadMapFile(data("olin_ac109/ac109_1.yaml")),
                                                   fm::loadMapFile(data("olin_ac109/ac109_2.yaml"))};
  auto placedOnline = [&](double factor, std::string& reason) {
    mg::MergeSettings s;
    s.first_placement_overlap = factor;
    mg::MergingPipeline p{s};
    p.feed(maps, {"robot1", "robot2"});
    p.estimateTransforms(0);
    p.feed(maps, {"robot1", "robot2"});  // unchanged: the held first placement is confirmed
    const bool merged = p.estimateTransforms(0);
    reason = p.results()[1].reason;
    return merged;
  };
  std::string reason;
  EXPECT_TRUE(placedOnline(2.0, reason)) << reason;
  EXPECT_FALSE(placedOnline(6.0, reason));
  EXPECT_NE(reason.find("first placement"), std::string::npos) << reason;
  EXPECT_FALSE(placedOnline(0.0, reason)) << "0: the rule is off for first placements";
  EXPECT_EQ(mg::MergeSettings{}.first_placement_overlap, 0.0) << "a wrong merge is worse than none";
  mg::MergeSettings below_one;  // a first placement by the strict rule needs at least the overlap any pair does
  below_one.first_placement_strict_overlap = 0.5;
  EXPECT_THROW(below_one.validate(), fm::SettingsError);
  mg::MergingPipeline offline{mg::MergeSettings{}};  // without ids: no first placement to hold back
  offline.feed(maps);
  mg::MergeSettings strict_everywhere;
  strict_everywhere.changed_overlap_factor = 6.0;
  mg::MergingPipeline p6{strict_everywhere};
  p6.feed(maps);
  EXPECT_TRUE(offline.estimateTransforms(0));
  EXPECT_FALSE(p6.estimateTransforms(0)) << "changed_overlap_factor applies offline too";
}

TEST(Merging, DifferentBuildingsAreNotMerged) {
  REQUIRE_DATA(data("upenn_levine/levinelobby.yaml"));
  mg::MergingPipeline p{mg::MergeSettings{}};
  p.feed({willow(), fm::loadMapFile(data("upenn_levine/levinelobby.yaml"))});
  EXPECT_FALSE(p.estimateTransforms(0));
  EXPECT_FALSE(p.results()[1].merged);
  EXPECT_NE(p.results()[1].reason.find("no confident match"), std::string::npos);
}

TEST(Merging, BadGridsAreRejectedWithTheirReasonAndTheRestStillMerges) {
  fm::OccupancyGridData wrong_size = filled(10, 10, 0);
  wrong_size.data.resize(50);
  fm::OccupancyGridData zero_res = filled(10, 10, 0, 0.0);
  mg::MergingPipeline p{mg::MergeSettings{}};
  p.feed({filled(40, 30, 0), fm::OccupancyGridData{}, filled(10, 10, -1), wrong_size, zero_res});
  p.estimateTransforms(0);
  const auto& r = p.results();
  EXPECT_NE(r[1].reason.find("empty"), std::string::npos) << r[1].reason;
  EXPECT_NE(r[2].reason.find("unknown"), std::string::npos) << r[2].reason;
  EXPECT_NE(r[3].reason.find("width * height"), std::string::npos) << r[3].reason;
  EXPECT_NE(r[4].reason.find("resolution"), std::string::npos) << r[4].reason;
  for (size_t k = 1; k < r.size(); ++k) EXPECT_FALSE(r[k].merged);
  EXPECT_TRUE(r[0].merged);  // the usable one is the global frame, and composes alone
  EXPECT_EQ(p.composeGrids().width, 40 + 2 * mg::MergeSettings{}.crop_padding);
}

TEST(Merging, CompositionModesCombineKnownCells) {
  fm::OccupancyGridData a = filled(4, 1, 0), b = filled(4, 1, 100), c = filled(4, 1, 100);
  a.data[3] = -1;
  for (const auto& [mode, expect] : std::vector<std::pair<std::string, int>>{{"max", 100}, {"mean", 67}, {"median", 100}}) {
    mg::MergeSettings s;
    s.composition = mode, s.crop_padding = 0;
    mg::MergingPipeline p(s);
    p.feed({a, b, c});
    p.setTransforms({fm::Pose2D{}, fm::Pose2D{}, fm::Pose2D{}});
    const auto m = p.composeGrids();
    ASSERT_EQ(m.width, 4);
    EXPECT_EQ(m.at(0, 0), expect) << mode;
    EXPECT_EQ(m.at(3, 0), 100) << mode;  // a does not know it: the others decide
  }
}

TEST(Merging, KnownPosesAcceptOnlyFinitePoses) {
  mg::MergingPipeline p{mg::MergeSettings{}};
  p.feed({filled(10, 10, 0), filled(10, 10, 0), filled(10, 10, 0)});
  p.setTransforms({fm::Pose2D{}, fm::Pose2D{std::nan(""), 0, 0}});
  EXPECT_TRUE(p.results()[0].merged);
  EXPECT_FALSE(p.results()[1].merged);  // NaN pose
  EXPECT_FALSE(p.results()[2].merged);  // no pose given
  EXPECT_EQ(p.results()[2].reason, "no initial pose given");
}

// Found by fuzz_merge_inputs: absurd resolutions overflowed the estimator's cell arithmetic, a far known pose
// asked for a merged grid of billions of cells.
TEST(Merging, AbsurdResolutionsAndFarPosesAreLeftOutNotMerged) {
  mg::MergingPipeline p{mg::MergeSettings{}};
  p.feed({filled(10, 10, 0), filled(10, 10, 0, 1e-258), filled(10, 10, 0, 1e3), filled(3000, 3000, 0, 0.2)});
  EXPECT_NE(p.results()[1].reason.find("0.001..10 m"), std::string::npos) << p.results()[1].reason;
  EXPECT_NE(p.results()[2].reason.find("0.001..10 m"), std::string::npos) << p.results()[2].reason;
  EXPECT_NE(p.results()[3].reason.find("2^26 cells"), std::string::npos) << p.results()[3].reason;  // 0.2 m -> 0.05 m
  p.estimateTransforms(0);
  for (size_t k = 1; k < 4; ++k) EXPECT_FALSE(p.results()[k].merged) << k;
  mg::MergingPipeline q{mg::MergeSettings{}};
  q.feed({filled(10, 10, 0), filled(10, 10, 0)});
  q.setTransforms({fm::Pose2D{}, fm::Pose2D{2e4, 0.0, 0.0}});
  EXPECT_FALSE(q.results()[1].merged);
  EXPECT_NE(q.results()[1].reason.find("10 km"), std::string::npos) << q.results()[1].reason;
  mg::MergingPipeline none{mg::MergeSettings{}};
  none.feed({filled(10, 10, 0, 0.0)});
  EXPECT_FALSE(none.estimateTransforms(0)) << "no usable grid";
}

TEST(GridComposer, AGridOfMoreThanItsCapIsNotMade) {
  const fm::OccupancyGridData a = filled(10, 10, 0);
  EXPECT_EQ(mg::composeGrids({{&a, fm::Pose2D{}}, {&a, fm::Pose2D{5e3, 5e3, 0.0}}}, 0.05, "max").cells(), 0u);
  EXPECT_GT(mg::composeGrids({{&a, fm::Pose2D{}}, {&a, fm::Pose2D{5.0, 5.0, 0.0}}}, 0.05, "max").cells(), 0u);
}

TEST(TransformGraph, TheLargestComponentAndItsStrongestEdges) {
  // 0-1 weak, 1-2 strong, 0-2 strong; 3-4 a separate pair.
  const std::vector<mg::PairEdge> edges{{0, 1, 1.1}, {1, 2, 3.0}, {0, 2, 2.0}, {3, 4, 5.0}};
  const mg::SpanningTree t = mg::maximumSpanningTree(5, edges, 0);
  EXPECT_EQ(t.root, 0u);
  EXPECT_EQ(t.parent[2], 0);
  EXPECT_EQ(t.parent[1], 2);  // via the strong edges, not 0-1 directly
  EXPECT_FALSE(t.contains(3));
  const mg::SpanningTree u = mg::maximumSpanningTree(5, edges, 3);  // the reference is in the smaller component
  EXPECT_EQ(u.root, 0u);
}

TEST(MergeSettings, BadValuesAreRefusedWithTheirName) {
  mg::MergeSettings s;
  s.composition = "average";
  EXPECT_THROW(s.validate(), std::exception);
  s = {};
  s.weak_confidence = 2.0;
  EXPECT_THROW(s.validate(), std::exception);
  s = {};
  s.kept_tolerance_angle = 0.0;
  EXPECT_THROW(s.validate(), std::exception);
}
