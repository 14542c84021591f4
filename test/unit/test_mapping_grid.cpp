#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <fstream>

#include "fleet_mapping/mapping/band_scan.h"
#include "fleet_mapping/mapping/grid_inserter.h"
#include "fleet_mapping/mapping/map_canvas.h"
#include "fleet_mapping/mapping/map_objects_file.h"
#include "fleet_mapping/common/map_file.h"
#include "fleet_mapping/mapping/mapper.h"
#include "fleet_mapping/mapping/voxel_point_map.h"
#include "fleet_mapping/mapping/tiled_grid.h"

namespace fm = fleet_mapping::mapping;

namespace {

fm::MapperSettings settings() {
  fm::MapperSettings s;
  s.robot_height = 0.4;
  return s;
}

// A level sensor at (0, 0, 0.2) looking along +x: identity rotation in a z-up frame.
Eigen::Isometry3d sensorAtOrigin() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0, 0, 0.2);
  return t;
}

// A wall of points at x = d (sensor frame, z up), y in [-w, w], heights between z0 and z1 world.
std::vector<Eigen::Vector3f> wall(double d, double w, double z0, double z1) {
  std::vector<Eigen::Vector3f> pts;
  for (double y = -w; y <= w; y += 0.005)
    for (double z = z0; z <= z1; z += 0.05) pts.emplace_back(d, y, z - 0.2);
  return pts;
}

}  // namespace

TEST(TiledGrid, GrowsByTilesAndClampsLogOdds) {
  fm::TiledGrid g(0.01);
  EXPECT_EQ(g.value(5, 5), fm::TiledGrid::kUnknown);
  g.update(5, 5, 27, -64, 112);
  g.update(-1000, 3000, -13, -64, 112);
  EXPECT_EQ(g.tileCount(), 2u);
  EXPECT_EQ(g.value(5, 5), 27);
  for (int i = 0; i < 10; ++i) g.update(5, 5, 27, -64, 112);
  EXPECT_EQ(g.value(5, 5), 112);  // clamped
  EXPECT_EQ(g.value(-1000, 3000), -13);
  EXPECT_EQ(g.cellOf(-0.001), -1);
}

TEST(TiledGrid, ExportsOccupancyValuesAndUnknown) {
  fm::TiledGrid g(0.05);
  g.update(0, 0, 112, -64, 112);
  g.update(1, 0, -64, -64, 112);
  const auto occ = g.toOccupancy(0.35, 0.65);
  EXPECT_EQ(occ.width, fm::TiledGrid::kTileSize);
  EXPECT_EQ(occ.at(0, 0), 100);
  EXPECT_EQ(occ.at(1, 0), 0);
  EXPECT_EQ(occ.at(2, 0), -1);
  EXPECT_DOUBLE_EQ(occ.origin.x(), 0.0);
  fm::TiledGrid back(0.05);
  back.fromOccupancy(occ, -64, 112);
  EXPECT_GT(back.value(0, 0), 0);
  EXPECT_LT(back.value(1, 0), 0);
  EXPECT_EQ(back.value(2, 0), fm::TiledGrid::kUnknown);
}

TEST(TiledGrid, AWindowReadsAsCellByCellAcrossTilesAndUnknown) {
  fm::TiledGrid g(0.01);
  for (int y = -70; y < 90; y += 3)
    for (int x = -100; x < 40; x += 2) g.set(x, y, static_cast<int8_t>((x * 7 + y * 3) % 100));
  const int x0 = -130, y0 = -75, w = 200, h = 180;  // past every tile on all sides, some tiles never made
  std::vector<int8_t> window(w * h, 0);
  g.readWindow(x0, y0, w, h, window.data());
  int differing = 0, known = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      differing += window[y * w + x] != g.value(x0 + x, y0 + y);
      known += window[y * w + x] != fm::TiledGrid::kUnknown;
    }
  EXPECT_EQ(differing, 0);
  EXPECT_EQ(known, 54 * 70);
}

TEST(TiledGrid, MemoryFollowsTheExploredArea) {
  fm::TiledGrid g(0.01);
  for (int y = 0; y < 500; ++y)
    for (int x = 0; x < 500; ++x) g.update(x, y, -13, -64, 112);  // 5 m x 5 m
  const size_t small = g.memoryBytes();
  for (int y = 0; y < 1000; ++y)
    for (int x = 0; x < 1000; ++x) g.update(x, y, -13, -64, 112);  // 10 m x 10 m
  EXPECT_NEAR(static_cast<double>(g.memoryBytes()) / small, 4.0, 0.3);
  EXPECT_LT(g.memoryBytes(), 1.2 * 1000 * 1000 + 100000);  // about one byte per cell
}

TEST(BandScan, RecentringTakesMostOfTheLeanOutOfABinWithManyPoints) {
  // One bearing, a wall 3 m ahead seen by 50 or 400 points with the noise model's sigma along the range: the
  // mean near the nearest point leans towards the sensor, more with more points; recentred, a fifth of it at most.
  const fm::MapperSettings plain = settings();
  fm::MapperSettings recentred = plain;
  recentred.recentre_sigmas = 2.5;
  const double sigma = plain.range_noise_base + plain.range_noise_quadratic * 2.6 * 2.6;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, sigma);
  const size_t ahead = static_cast<size_t>(M_PI / plain.bearing_step);
  for (int n : {50, 400}) {
    double lean_plain = 0.0, lean_recentred = 0.0;
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<Eigen::Vector3f> pts;
      for (int k = 0; k < n; ++k) pts.emplace_back(3.0 + noise(rng), 0.0, 0.1 + 0.0005 * k - 0.2);
      lean_plain += (3.0 - fm::buildBandScan(fleet_mapping::PointView::of(pts), sensorAtOrigin(), plain).hit[ahead]) / 20;
      lean_recentred += (3.0 - fm::buildBandScan(fleet_mapping::PointView::of(pts), sensorAtOrigin(), recentred).hit[ahead]) / 20;
    }
    std::printf("%d points: the plain mean %.1f mm in front of the wall, recentred %.1f mm\n", n, 1e3 * lean_plain, 1e3 * lean_recentred);
    EXPECT_GT(lean_plain, 0.2 * sigma) << n << " points";
    EXPECT_LT(std::abs(lean_recentred), 0.2 * lean_plain) << n << " points";
  }
}

TEST(BandScan, KeepsTheBandAndTheNearestPointPerBearing) {
  auto pts = wall(2.0, 0.5, 0.1, 0.35);
  const auto behind = wall(3.0, 0.5, 0.1, 0.35);
  pts.insert(pts.end(), behind.begin(), behind.end());
  const auto high = wall(1.0, 0.5, 0.6, 1.0);  // above the robot: passable
  pts.insert(pts.end(), high.begin(), high.end());
  pts.emplace_back(NAN, 0, 0);
  const auto scan = fm::buildBandScan(fleet_mapping::PointView::of(pts), sensorAtOrigin(), settings());
  const size_t ahead = static_cast<size_t>(M_PI / scan.step);  // bearing 0
  EXPECT_NEAR(scan.hit[ahead], 2.0, 0.01);
  EXPECT_EQ(scan.invalid_points, 1u);
  EXPECT_GT(scan.obstacle_points, 0u);
  EXPECT_TRUE(std::isinf(scan.hit[ahead + static_cast<size_t>(M_PI / 2 / scan.step)]));  // nothing to the left
}

TEST(BandScan, FloorPointsGiveFreeRangeNotObstacles) {
  std::vector<Eigen::Vector3f> pts;
  for (double x = 0.5; x <= 3.0; x += 0.01) pts.emplace_back(x, 0.0, -0.2 + 0.01);  // floor at 1 cm
  const auto scan = fm::buildBandScan(fleet_mapping::PointView::of(pts), sensorAtOrigin(), settings());
  const size_t ahead = static_cast<size_t>(M_PI / scan.step);
  EXPECT_TRUE(std::isinf(scan.hit[ahead]));
  EXPECT_NEAR(scan.floor[ahead], 3.0, 0.011);
}

TEST(GridInserter, MarksTheWallAndClearsTheWayToIt) {
  fm::TiledGrid g(0.01);
  fm::GridInserter ins(settings());
  const auto pts = wall(2.005, 0.5, 0.1, 0.35);  // the middle of cell column 200
  const auto scan = fm::buildBandScan(fleet_mapping::PointView::of(pts), sensorAtOrigin(), settings());
  ins.insert(scan, g);
  EXPECT_GT(g.value(200, 0), 0);     // the wall cells
  EXPECT_GT(g.value(200, 30), 0);
  EXPECT_LT(g.value(100, 0), 0);     // free on the way
  EXPECT_LT(g.value(199, 10), 0);
  EXPECT_EQ(g.value(250, 0), fm::TiledGrid::kUnknown);  // behind the wall: never seen
  EXPECT_EQ(g.value(-50, 0), fm::TiledGrid::kUnknown);  // behind the sensor
}

TEST(GridInserter, EachCellOnceAScanAndMovedObstaclesFade) {
  fm::TiledGrid g(0.01);
  fm::GridInserter ins(settings());
  const auto near = fm::buildBandScan(fleet_mapping::PointView::of(wall(1.0, 0.3, 0.1, 0.35)), sensorAtOrigin(), settings());
  const auto far = fm::buildBandScan(fleet_mapping::PointView::of(wall(2.0, 0.3, 0.1, 0.35)), sensorAtOrigin(), settings());
  ins.insert(near, g);
  EXPECT_EQ(g.value(50, 0), -13);  // one miss, although many rays of the scan cross this cell
  for (int i = 0; i < 3; ++i) ins.insert(near, g);
  EXPECT_GT(g.value(100, 0), 0);
  for (int i = 0; i < 20; ++i) ins.insert(far, g);  // the obstacle moved away
  EXPECT_LT(g.value(100, 0), 0);
  EXPECT_EQ(g.value(50, 0), -64);  // clamped at log_odds_min
}

TEST(TiledGrid, NegativeCellsAroundTheOriginWork) {
  fm::TiledGrid g(0.01);
  g.update(-1, -1, 27, -64, 112);  // tile (-1, -1): its key is all ones
  g.update(-64, -64, 27, -64, 112);
  g.update(0, 0, -13, -64, 112);
  EXPECT_EQ(g.value(-1, -1), 27);
  EXPECT_EQ(g.value(-64, -64), 27);
  EXPECT_EQ(g.value(0, 0), -13);
  EXPECT_EQ(g.tileCount(), 2u);
}

TEST(MapCanvas, GrowsPastTheTilesByItsMarginWhereLessIsLeft) {
  fm::MapCanvas canvas(128);
  EXPECT_TRUE(canvas.cover({0, 0, 64, 64}));
  EXPECT_EQ(canvas.cells().x0, -128);
  EXPECT_EQ(canvas.cells().x1, 192);
  EXPECT_FALSE(canvas.cover({-64, 0, 128, 128})) << "inside: no new size";
  EXPECT_TRUE(canvas.cover({-64, 0, 256, 128}));
  EXPECT_EQ(canvas.cells().x1, 256 + 128) << "crossed: the margin past the tiles";
  EXPECT_EQ(canvas.cells().x0, -64 - 128) << "64 cells of room left: out to the margin while it grows anyway";
  EXPECT_EQ(canvas.cells().y1, 128 + 128) << "the same";
  EXPECT_EQ(canvas.cells().y0, -128) << "a margin's room left: stays";
  EXPECT_TRUE(canvas.holds(0, 0, 128));
  EXPECT_FALSE(canvas.holds(0, 0, 129)) << "128 cells to the bottom side";
  EXPECT_FALSE(canvas.holds(400, 0, 0)) << "outside";
}

TEST(TiledGrid, ExportsOverACanvasWithTilesInTheirCells) {
  fm::TiledGrid g(0.01);
  g.set(5, 7, 127);     // occupied
  g.set(-60, 70, -127);  // free, in another tile
  const fleet_mapping::CellBox canvas{-128, -64, 128, 192};
  const fleet_mapping::OccupancyGridData o = g.toOccupancy(0.25, 0.65, &canvas);
  ASSERT_EQ(o.width, 256);
  ASSERT_EQ(o.height, 256);
  EXPECT_NEAR(o.origin.x(), -1.28, 1e-9);
  EXPECT_EQ(o.at(5 + 128, 7 + 64), 100);
  EXPECT_EQ(o.at(-60 + 128, 70 + 64), 0);
  EXPECT_EQ(o.at(0, 0), -1) << "canvas beyond the tiles is unknown";
  const fleet_mapping::CellBox cut{0, 0, 32, 32};  // a canvas that cuts tiles keeps what falls inside
  const fleet_mapping::OccupancyGridData c = g.toOccupancy(0.25, 0.65, &cut);
  EXPECT_EQ(c.width, 32);
  EXPECT_EQ(c.at(5, 7), 100);
}

TEST(VoxelPointMap, KeepsOnePointPerVoxelInTheMapFrame) {
  fm::VoxelPointMap vox(0.05, 1, 4.0);
  std::vector<Eigen::Vector3f> pts = {{1.0f, 0.0f, 0.0f}, {1.01f, 0.01f, 0.01f}, {2.0f, 0.0f, 0.0f}, {NAN, 0, 0},
                                      {5.0f, 0.0f, 0.0f}};  // the last is beyond max_range
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(-3.0, 0.0, 1.0);
  EXPECT_EQ(vox.insert(fleet_mapping::PointView::of(pts), T), 2u);
  EXPECT_EQ(vox.insert(fleet_mapping::PointView::of(pts), T), 0u);  // nothing new the second time
  const auto c = vox.centres();
  ASSERT_EQ(c.size(), 2u);
  for (const auto& p : c) {
    EXPECT_NEAR(p.z(), 1.025f, 1e-5);
    EXPECT_TRUE(std::abs(p.x() - (-1.975f)) < 1e-4 || std::abs(p.x() - (-0.975f)) < 1e-4) << p.x();
  }
}

TEST(Mapper, ObjectsSeenAgainNearbyAreTheSameObject) {
  fm::Mapper m(settings(), fm::MatcherSettings{});
  m.placeObject({"mug", {1.0, 2.0, 0.7}, 0.3});
  m.placeObject({"mug", {1.1, 2.05, 0.7}, 0.6});  // same mug, seen again
  m.placeObject({"mug", {4.0, 2.0, 0.7}, 0.5});   // another mug
  m.placeObject({"box", {1.0, 2.0, 0.0}, 0.9});   // another object at the same place
  ASSERT_EQ(m.objects().size(), 3u);
  EXPECT_DOUBLE_EQ(m.objects()[0].belief, 0.6);
  EXPECT_NEAR(m.objects()[0].position.x(), 1.1, 1e-12);
}

// The objects kept on a map survive a save and a load; a damaged file is refused with its name.
TEST(MapObjectsFile, SaveThenLoadKeepsNamesPositionsAndBeliefs) {
  namespace fmm = fleet_mapping::mapping;
  const std::string base = ::testing::TempDir() + "/objects_map";
  const std::vector<fmm::MapObject> objects = {{"bin", Eigen::Vector3d(3.6, 2.4, 0.2), 0.82}, {"crate", Eigen::Vector3d(-1.25, 0.5, 0.1), 0.3}};
  EXPECT_EQ(fmm::saveMapObjects(objects, base), base + "_objects.yaml");
  const auto back = fmm::loadMapObjects(base + "_objects.yaml");
  ASSERT_EQ(back.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back[i].name, objects[i].name);
    EXPECT_LT((back[i].position - objects[i].position).norm(), 1e-4);
    EXPECT_NEAR(back[i].belief, objects[i].belief, 1e-3);
  }
  fmm::saveMapObjects({}, base);
  EXPECT_TRUE(fmm::loadMapObjects(base + "_objects.yaml").empty());
  std::ofstream(base + "_objects.yaml") << "objects:\n  - {name: bin, position: [1, 2], belief: 0.5}\n";
  try {
    fmm::loadMapObjects(base + "_objects.yaml");
    ADD_FAILURE() << "a two-number position was accepted";
  } catch (const fleet_mapping::MapFileError& e) {
    EXPECT_NE(std::string(e.what()).find("object 1"), std::string::npos) << e.what();
  }
}
