// The static map kept current with the cameras' obstacles: a moved box cleared where the map had it and marked where
// it is, walls never erased (synthetic rooms and real Willow Garage walls), refused footprints, edits kept when the
// source map is republished; and the locator from pixels to boxes (one camera flagged, absurd boxes refused).
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "fleet_mapping/common/map_file.h"
#include "fleet_mapping/common/polygon_cells.h"
#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/infrastructure/map_obstacle_edits.h"
#include "fleet_mapping/infrastructure/obstacle_locator.h"

namespace fm = fleet_mapping;
namespace fi = fleet_mapping::infrastructure;

namespace {

fi::Footprint rect(double cx, double cy, double sx, double sy, double yaw = 0.0) {
  fi::UprightBox b;
  b.centre = {cx, cy, 0.25}, b.size = {sx, sy, 0.5}, b.yaw = yaw;
  return fi::footprintOf(b);
}

void fill(fm::OccupancyGridData& m, const fi::Footprint& f, int8_t v) {
  fm::forEachPolygonSpan(m, f, {0, 0, m.width, m.height},
                         [&](int y, int a, int b) { std::fill_n(&m.data[static_cast<size_t>(y) * m.width + a], b - a + 1, v); });
}

// 5 m x 5 m at 5 cm, free inside, walls round it and a wall at x 2.5..2.6 from y 1 to 5.
fm::OccupancyGridData room() {
  fm::OccupancyGridData m;
  m.width = m.height = 100, m.resolution = 0.05;
  m.data.assign(m.cells(), 0);
  for (int i = 0; i < 100; ++i) m.data[i] = m.data[99 * 100 + i] = m.data[i * 100] = m.data[i * 100 + 99] = 100;
  for (int y = 20; y < 100; ++y) m.data[y * 100 + 50] = m.data[y * 100 + 51] = 100;
  return m;
}

size_t occupiedIn(const fm::OccupancyGridData& m, const fi::Footprint& f) {
  size_t n = 0;
  fm::forEachPolygonSpan(m, f, {0, 0, m.width, m.height}, [&](int y, int a, int b) {
    for (int x = a; x <= b; ++x) n += m.at(x, y) >= 50;
  });
  return n;
}

size_t wallCellsLost(const fm::OccupancyGridData& walls, const fm::OccupancyGridData& now) {
  size_t lost = 0;
  for (size_t i = 0; i < walls.data.size(); ++i) lost += walls.data[i] >= 50 && now.data[i] < 50;
  return lost;
}

}  // namespace

TEST(MapObstacleEdits, AMovedBoxIsClearedWhereItWasAndMarkedWhereItIs) {
  const fm::OccupancyGridData walls = room();
  fm::OccupancyGridData mapped = walls;
  const fi::Footprint old_place = rect(1.0, 1.0, 0.6, 0.4), new_place = rect(1.5, 3.0, 0.6, 0.4, 0.5);
  fill(mapped, rect(1.01, 0.99, 0.72, 0.52), 100);  // the mapper drew it 1 cm off and 6 cm larger each side
  fi::MapObstacleEdits edits;
  edits.setSource(mapped);
  const fi::EditCounts c = edits.place(7, new_place, &old_place);
  EXPECT_FALSE(c.refused);
  EXPECT_EQ(occupiedIn(edits.map(), rect(1.01, 0.99, 0.72, 0.52)), 0u) << "the old place is free";
  EXPECT_GE(occupiedIn(edits.map(), new_place), 90u) << "0.24 m2 at 5 cm is 96 cells";
  EXPECT_EQ(c.cleared, occupiedIn(mapped, rect(1.01, 0.99, 0.72, 0.52)));
  EXPECT_EQ(c.marked, occupiedIn(edits.map(), new_place));
  EXPECT_EQ(wallCellsLost(walls, edits.map()), 0u);
  edits.setSource(mapped);  // the map republished, the box still drawn at its old place
  EXPECT_EQ(occupiedIn(edits.map(), rect(1.01, 0.99, 0.72, 0.52)), 0u) << "edits kept";
  EXPECT_GE(occupiedIn(edits.map(), new_place), 90u);
  const fi::Footprint third = rect(3.5, 1.5, 0.6, 0.4);
  const size_t at_new = occupiedIn(edits.map(), new_place);
  const fi::EditCounts again = edits.place(7, third);  // moved on: cleared where the editor had put it
  EXPECT_EQ(occupiedIn(edits.map(), new_place), 0u);
  EXPECT_EQ(again.cleared, at_new);
  EXPECT_EQ(again.marked, occupiedIn(edits.map(), third));
  edits.remove(7);
  EXPECT_EQ(occupiedIn(edits.map(), third), 0u) << "gone";
}

TEST(MapObstacleEdits, WallsStayWhenABoxAgainstThemOrAFootprintOverThemIsCleared) {
  const fm::OccupancyGridData walls = room();
  fm::OccupancyGridData mapped = walls;
  const fi::Footprint against = rect(2.2, 3.0, 0.6, 0.8);  // its +x side at x 2.5, touching the wall
  fill(mapped, against, 100);
  fi::MapObstacleEdits edits;
  edits.setSource(mapped);
  edits.place(1, rect(1.0, 3.0, 0.6, 0.8), &against);
  EXPECT_EQ(wallCellsLost(walls, edits.map()), 0u);
  EXPECT_LE(occupiedIn(edits.map(), rect(2.2, 3.0, 0.55, 0.8)), 2u * 17u) << "at most a strip by the wall stays";
  const fi::Footprint over = rect(2.55, 2.0, 1.0, 1.0, 0.3);  // right over the wall
  edits.place(2, rect(1.0, 4.4, 0.3, 0.3), &over);
  EXPECT_EQ(wallCellsLost(walls, edits.map()), 0u);
  edits.place(3, rect(2.0, 0.05, 0.8, 0.5), nullptr);
  edits.remove(3);  // across the outer wall
  EXPECT_EQ(wallCellsLost(walls, edits.map()), 0u);
}

TEST(MapObstacleEdits, FootprintsTooLargeOrNotFiniteAreRefused) {
  fi::MapObstacleEdits edits;
  edits.setSource(room());
  EXPECT_TRUE(edits.place(1, rect(2.5, 2.5, 50.0, 50.0)).refused) << "a box larger than the map";
  EXPECT_TRUE(edits.place(2, rect(NAN, 2.5, 0.5, 0.5)).refused);
  EXPECT_TRUE(edits.place(3, {{0, 0}, {1, 1}}).refused);
  const fi::Footprint far_off = rect(2.5, 2.5, 0.5, 0.5), huge = rect(0, 0, 1e9, 1e9);
  EXPECT_TRUE(edits.place(4, far_off, &huge).refused);
  EXPECT_FALSE(edits.place(5, rect(500.0, 500.0, 0.5, 0.5)).refused) << "off the map: nothing to draw, no harm";
  EXPECT_EQ(wallCellsLost(room(), edits.map()), 0u);
  EXPECT_THROW(fi::MapObstacleEdits({0.1, -1.0, 50}), fm::SettingsError);
}

// Real walls: boxes placed in the free space of Willow Garage near its walls, drawn into the map as a mapper would
// (with a few centimetres of error), then cleared from a slightly wrong estimate. No wall cell may be lost.
TEST(MapObstacleEdits, RealWillowWallsSurviveTwoHundredBoxesClearedNextToThem) {
  const std::string path = std::string(FM_SOURCE_DIR) + "/../shared/data/maps/willow/navigation_stage_willow-full-0.05.pgm";
  if (!std::ifstream(path)) GTEST_SKIP() << "SKIPPED: ../shared/data not present (" << path << ")";
  fm::MapImageRules rules;
  rules.resolution = 0.05;
  const fm::OccupancyGridData walls = fm::loadMapImage(path, rules);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  size_t tried = 0, boxes = 0, box_cells = 0, box_cells_left = 0, lost = 0;
  while (boxes < 200 && ++tried < 200000) {
    const double x = u(rng) * walls.width * 0.05, y = u(rng) * walls.height * 0.05, yaw = u(rng) * M_PI;
    const double sx = 0.2 + 0.8 * u(rng), sy = 0.2 + 0.8 * u(rng);
    const fi::Footprint truth = rect(x, y, sx, sy, yaw);
    if (occupiedIn(walls, truth) || !occupiedIn(walls, rect(x, y, sx + 0.3, sy + 0.3, yaw))) continue;  // free, by a wall
    size_t unknown = 0;
    fm::forEachPolygonSpan(walls, truth, {0, 0, walls.width, walls.height}, [&](int yy, int a, int b) {
      for (int xx = a; xx <= b; ++xx) unknown += walls.at(xx, yy) < 0;
    });
    if (unknown) continue;
    ++boxes;
    fm::OccupancyGridData mapped = walls;
    fill(mapped, truth, 100);
    fi::MapObstacleEdits edits;
    edits.setSource(mapped);
    const fi::Footprint estimate = rect(x + 0.03 * (u(rng) - 0.5), y + 0.03 * (u(rng) - 0.5), sx + 0.02, sy - 0.02,
                                        yaw + 0.03 * (u(rng) - 0.5));
    edits.place(1, rect(-100, -100, 0.5, 0.5), &estimate);  // moved off the map
    lost += wallCellsLost(walls, edits.map());
    box_cells += occupiedIn(mapped, truth), box_cells_left += occupiedIn(edits.map(), truth);
  }
  ASSERT_EQ(boxes, 200u);
  EXPECT_EQ(lost, 0u) << "wall cells erased";
  EXPECT_LT(box_cells_left, box_cells / 10) << "most of every box cleared: " << box_cells_left << " of " << box_cells
                                            << " cells left";
  std::printf("willow: %zu boxes by walls, %zu of %zu box cells left as walls\n", boxes, box_cells_left, box_cells);
}

TEST(ObstacleLocator, PixelsInTwoCamerasGiveTheBoxOneCameraIsFlaggedAbsurdOnesRefused) {
  fi::CameraModel a, b;
  a.k = b.k = fi::CameraModel::intrinsics(640, 480, 60.0 * M_PI / 180.0);
  a.world_T_optical = fi::CameraModel::lookAt({0, 0, 2.5}, {3, 3, 0});
  b.world_T_optical = fi::CameraModel::lookAt({6, 0, 2.5}, {3, 3, 0});
  fi::UprightBox truth;
  truth.centre = {3.2, 2.8, 0.3}, truth.size = {0.6, 0.4, 0.6}, truth.yaw = 0.4;
  auto seen = [&](const fi::CameraModel& m, const fi::UprightBox& box, const std::string& label) {
    fi::BoxObservation o;
    o.label = label, o.score = 0.9;
    const fi::BoxPoints p = fi::boxKeypoints(box);
    for (int k = 0; k < fi::kKeypoints; ++k) m.project(p[k], o.pixels[k]);
    return o;
  };
  std::vector<fi::CameraFrame> frames = {{a, {seen(a, truth, "box")}}, {b, {seen(b, truth, "box")}}};
  fi::LocatorSettings s;
  auto found = fi::locateBoxes(frames, s);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_LT((found[0].estimate.box.centre - truth.centre).norm(), 0.01);
  EXPECT_EQ(found[0].estimate.cameras, 2);
  frames.pop_back();
  found = fi::locateBoxes(frames, s);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_TRUE(found[0].estimate.from_floor) << "one camera: the floor fallback, flagged";
  s.single_camera = false;
  EXPECT_TRUE(fi::locateBoxes(frames, s).empty());
  fi::UprightBox huge = truth;
  huge.size = {8.0, 6.0, 2.0};
  frames = {{a, {seen(a, huge, "box")}}, {b, {seen(b, huge, "box")}}};
  int refused = 0;
  EXPECT_TRUE(fi::locateBoxes(frames, fi::LocatorSettings{}, &refused).empty());
  EXPECT_EQ(refused, 1);
  frames = {{a, {seen(a, truth, "box")}}, {b, {seen(b, truth, "box")}}};
  frames[1].boxes[0].score = 0.1;  // below min_score: one camera left
  found = fi::locateBoxes(frames, fi::LocatorSettings{});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].estimate.cameras, 1);
}
