// The layered costmap core: costmap_2d's contract (bounds only grow, layers write inside their box, disabled
// layers are skipped), its cost values and translation, the static layer's patches, and inflation equal to
// costmap_2d's cost function cell for cell.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "fleet_mapping/costmap/camera_obstacle_layer.h"
#include "fleet_mapping/costmap/distance_field.h"
#include "fleet_mapping/costmap/footprint.h"
#include "fleet_mapping/costmap/inflation_layer.h"
#include "fleet_mapping/costmap/layered_costmap.h"
#include "fleet_mapping/costmap/static_layer.h"

namespace fm = fleet_mapping;
namespace fc = fleet_mapping::costmap;

namespace {

// width x height at res, all free, with an occupied cell at each (x, y) given.
fm::OccupancyGridData grid(int w, int h, double res, std::vector<std::pair<int, int>> walls = {}) {
  fm::OccupancyGridData g;
  g.width = w, g.height = h, g.resolution = res;
  g.data.assign(static_cast<size_t>(w) * h, 0);
  for (auto [x, y] : walls) g.data[static_cast<size_t>(y) * w + x] = 100;
  return g;
}

struct Stack {
  fc::LayeredCostmap costmap;
  std::shared_ptr<fc::StaticLayer> map = std::make_shared<fc::StaticLayer>();
  std::shared_ptr<fc::InflationLayer> inflation;
  explicit Stack(const fc::InflationSettings& s = {}) : inflation(std::make_shared<fc::InflationLayer>(s)) {
    costmap.addLayer(inflation, "inflation");  // added first on purpose: it must still run last
    costmap.addLayer(map, "static");
    costmap.setFootprint(fc::circleFootprint(0.1));
  }
};

// costmap_2d's InflationLayer::computeCost on exact distances, by brute force over every lethal cell.
uint8_t expectedCost(const fm::OccupancyGridData& g, int x, int y, double inscribed, const fc::InflationSettings& s) {
  double best = 1e9;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i)
      if (g.at(i, j) >= 100) best = std::min(best, std::hypot(i - x, j - y));
  const int cell_radius = static_cast<int>(std::ceil(s.inflation_radius / g.resolution));
  if (best == 0.0) return fc::kLethal;
  if (best > cell_radius) return 0;
  if (best * g.resolution <= inscribed) return fc::kInscribed;
  return static_cast<uint8_t>(252 * std::exp(-s.cost_scaling_factor * (best * g.resolution - inscribed)));
}

}  // namespace

TEST(CostValues, TranslationIsCostmap2dsTable) {
  EXPECT_EQ(fc::costToOccupancy(0), 0);
  EXPECT_EQ(fc::costToOccupancy(253), 99);
  EXPECT_EQ(fc::costToOccupancy(254), 100);
  EXPECT_EQ(fc::costToOccupancy(255), -1);
  EXPECT_EQ(fc::costToOccupancy(1), 1);
  EXPECT_EQ(fc::costToOccupancy(252), 98);
  for (int c = 0; c < 256; ++c) {  // back and forth lands on a cost with the same published value
    const int8_t v = fc::costToOccupancy(static_cast<uint8_t>(c));
    EXPECT_EQ(fc::costToOccupancy(fc::occupancyToCost(v)), v) << c;
    if (c > 0 && c < 253) {
      EXPECT_GE(v, fc::costToOccupancy(static_cast<uint8_t>(c - 1)));
    }
  }
}

TEST(Inflation, EqualsCostmap2dsFormulaCellForCell) {
  fc::InflationSettings s;
  s.inflation_radius = 0.3, s.cost_scaling_factor = 6.0;
  Stack st(s);
  const fm::OccupancyGridData g = grid(30, 24, 0.02, {{5, 5}, {6, 5}, {20, 12}, {20, 13}, {29, 23}, {0, 20}});
  st.map->setMap(g);
  st.costmap.updateMap(0, 0, 0);
  const double inscribed = st.costmap.inscribedRadius();
  EXPECT_NEAR(inscribed, 0.1 * std::cos(M_PI / 16), 1e-9);
  int mismatches = 0, inflated = 0;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const uint8_t want = expectedCost(g, x, y, inscribed, s), got = st.costmap.costmap().cost(x, y);
      mismatches += want != got;
      inflated += got > 0 && got < fc::kInscribed;
      if (want != got) ADD_FAILURE() << "cell " << x << "," << y << ": " << int(got) << " != " << int(want);
      if (mismatches > 5) return;
    }
  EXPECT_GT(inflated, 100);  // the decay was exercised, not only lethal and inscribed cells
}

TEST(DistanceField, ExactInsideItsBoxForSmallAndLargeRadii) {
  fm::GridGeometry geo;
  geo.width = 120, geo.height = 90, geo.resolution = 0.05;
  fc::Costmap c(geo, fc::kFreeSpace);
  std::mt19937 rng(3);
  for (int k = 0; k < 40; ++k) c.setCost(rng() % 120, rng() % 90, fc::kLethal);
  const fc::CellBox box{30, 20, 95, 70};
  const fc::CostSet lethal = fc::costSet({fc::kLethal});
  for (int max_cells : {12, 45}) {  // the 16-bit bounded passes, then the envelope
    const int margin = max_cells / 2;
    const fc::DistanceField f = fc::distanceField(c, box, lethal, max_cells, margin);
    ASSERT_EQ(f.d2.size(), static_cast<size_t>(box.width()) * box.height());
    int mismatches = 0, near = 0;
    for (int y = box.y0; y < box.y1; ++y)
      for (int x = box.x0; x < box.x1; ++x) {
        int32_t best = fc::DistanceField::kFar;  // brute force over the sources the box and its margin hold
        for (int j = box.y0 - margin; j < box.y1 + margin; ++j)
          for (int i = box.x0 - margin; i < box.x1 + margin; ++i)
            if (c.cost(i, j) == fc::kLethal) best = std::min(best, (i - x) * (i - x) + (j - y) * (j - y));
        const bool within = best <= max_cells * max_cells;
        near += within;
        mismatches += within ? f.squared(x, y) != best : f.squared(x, y) <= max_cells * max_cells;
      }
    EXPECT_EQ(mismatches, 0) << "max_cells " << max_cells;
    EXPECT_GT(near, 1000) << "max_cells " << max_cells;
  }
}

TEST(Inflation, UnknownCellsTakeOnlyInscribedUnlessAsked) {
  for (bool inflate_unknown : {false, true}) {
    fc::InflationSettings s;
    s.inflate_unknown = inflate_unknown;
    Stack st(s);
    fm::OccupancyGridData g = grid(40, 40, 0.05, {{20, 20}});
    g.data[20 * 40 + 24] = -1;  // 4 cells = 0.2 m from the wall: beyond inscribed, inside the radius
    g.data[20 * 40 + 21] = -1;  // next to it: inscribed
    st.map->setMap(g);
    st.costmap.updateMap(0, 0, 0);
    EXPECT_EQ(st.costmap.costmap().cost(21, 20), fc::kInscribed);
    EXPECT_EQ(st.costmap.costmap().cost(24, 20), inflate_unknown ? st.inflation->computeCost(4.0) : fc::kNoInformation);
  }
}

TEST(LayeredCostmap, AnUpdateRewritesOnlyItsBoxAndMatchesAFullInflation) {
  Stack st;
  fm::OccupancyGridData g = grid(200, 150, 0.05, {{50, 50}, {150, 100}});
  st.map->setMap(g);
  st.costmap.updateMap(0, 0, 0);
  const std::vector<uint8_t> before = st.costmap.costmap().costs();
  fc::GridPatch patch{90, 60, 10, 10, std::vector<int8_t>(100, 0)};
  patch.data[55] = 100;  // a new obstacle at (95, 65)
  std::string why;
  ASSERT_TRUE(st.map->applyUpdate(patch, why)) << why;
  const fc::CellBox box = st.costmap.updateMap(0, 0, 0);
  const int r = st.inflation->cellRadius();
  EXPECT_LE(box.x0, 95 - r);  // the changed cell (not the whole patch) grown by the inflation radius
  EXPECT_GE(box.x1, 96 + r);
  EXPECT_GT(box.x0, 90 - r);
  EXPECT_LT(box.width(), 200);
  g.data[65 * 200 + 95] = 100;
  Stack fresh;
  fresh.map->setMap(g);
  fresh.costmap.updateMap(0, 0, 0);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const size_t i = static_cast<size_t>(y) * 200 + x;
      if (!box.contains(x, y)) {
        ASSERT_EQ(st.costmap.costmap().costs()[i], before[i]) << "outside the box " << x << "," << y;
      }
      ASSERT_EQ(st.costmap.costmap().costs()[i], fresh.costmap.costmap().costs()[i]) << x << "," << y;
    }
  EXPECT_EQ(st.costmap.costmap().cost(95, 65), fc::kLethal);
}

// The inflation layer keeps its distance field between updates (new obstacles folded in, removed ones measured
// again around them): after every one of 40 random patches that add and remove obstacles, the costmap equals
// one inflated from scratch on the same map, cell for cell.
TEST(LayeredCostmap, UpdatesThatAddAndRemoveObstaclesMatchAFreshInflationEveryTime) {
  fc::InflationSettings s;
  s.inflation_radius = 0.4, s.cost_scaling_factor = 5.0;
  Stack st(s);
  std::mt19937 rng(11);
  fm::OccupancyGridData g = grid(160, 120, 0.05);
  for (int k = 0; k < 60; ++k) g.data[rng() % g.data.size()] = 100;
  st.map->setMap(g);
  st.costmap.updateMap(0, 0, 0);
  for (int step = 0; step < 40; ++step) {
    fc::GridPatch p{static_cast<int>(rng() % 140), static_cast<int>(rng() % 100), 1 + static_cast<int>(rng() % 20),
                    1 + static_cast<int>(rng() % 20), {}};
    for (int y = p.y; y < p.y + p.height; ++y)  // each cell kept, cleared or made a wall
      for (int x = p.x; x < p.x + p.width; ++x) {
        const int8_t old = g.at(x, y), v = rng() % 3 == 0 ? (old ? 0 : 100) : old;
        p.data.push_back(v), g.data[static_cast<size_t>(y) * g.width + x] = v;
      }
    std::string why;
    ASSERT_TRUE(st.map->applyUpdate(p, why)) << why;
    st.costmap.updateMap(0, 0, 0);
    Stack fresh(s);
    fresh.map->setMap(g);
    fresh.costmap.updateMap(0, 0, 0);
    ASSERT_EQ(st.costmap.costmap().costs(), fresh.costmap.costmap().costs()) << "after patch " << step;
  }
}

TEST(DistanceField, TheSparseFieldOfAFewSourcesIsExact) {
  const std::vector<std::pair<int, int>> sources = {{10, 10}, {11, 10}, {12, 10}, {40, 25}, {41, 26}, {-5, 30}};
  const fc::CellBox box{0, 0, 50, 40};
  fc::DistanceField f;
  fc::sparseDistanceField(sources, box, 15, f);
  for (int y = box.y0; y < box.y1; ++y)
    for (int x = box.x0; x < box.x1; ++x) {
      int best = fc::DistanceField::kFar;
      for (auto [sx, sy] : sources) best = std::min(best, (sx - x) * (sx - x) + (sy - y) * (sy - y));
      if (best <= 15 * 15) ASSERT_EQ(f.squared(x, y), best) << x << "," << y;
      else ASSERT_GT(f.squared(x, y), 15 * 15) << x << "," << y;
    }
}

TEST(StaticLayer, AMapOrPatchThatChangesNoCostCostsNoUpdate) {
  Stack st;
  fm::OccupancyGridData g = grid(120, 90, 0.05, {{50, 50}});
  st.map->setMap(g);
  EXPECT_FALSE(st.costmap.updateMap(0, 0, 0).empty());
  fc::GridPatch same{30, 30, 20, 20, {}};
  for (int r = 0; r < 20; ++r)
    for (int c = 0; c < 20; ++c) same.data.push_back(g.at(30 + c, 30 + r));
  same.data[0] = 40;  // occupancy 40 is below the lethal threshold: free, as it was
  std::string why;
  ASSERT_TRUE(st.map->applyUpdate(same, why)) << why;
  EXPECT_TRUE(st.costmap.updateMap(0, 0, 0).empty());
  st.map->setMap(g);  // the same map republished
  EXPECT_TRUE(st.costmap.updateMap(0, 0, 0).empty());
  g.data[10 * 120 + 100] = 100;  // one cell more: only round it
  st.map->setMap(g);
  const fc::CellBox box = st.costmap.updateMap(0, 0, 0);
  EXPECT_TRUE(box.contains(100, 10));
  EXPECT_LT(box.width(), 2 * st.inflation->cellRadius() + 4);
}

namespace {

// Breaks the contract on purpose: shrinks the bounds it is given, and writes 7 everywhere.
class BadLayer : public fc::Layer {
 public:
  void updateBounds(double, double, double, fc::Bounds& b) override {
    if (!b.empty()) b = {b.min_x + 1.0, b.min_y + 1.0, b.min_x + 1.1, b.min_y + 1.1};
  }
  void updateCosts(fc::Costmap& master, const fc::CellBox& box) override { boxes.push_back(box), master.fill(box, 7); }
  std::vector<fc::CellBox> boxes;
};

}  // namespace

TEST(LayeredCostmap, BoundsOnlyGrowAndShrinkingIsReported) {
  fc::LayeredCostmap costmap;
  auto map = std::make_shared<fc::StaticLayer>();
  auto bad = std::make_shared<BadLayer>();
  costmap.addLayer(map, "static");
  costmap.addLayer(bad, "bad");
  std::vector<std::string> warnings;
  costmap.setWarningSink([&](const std::string& w) { warnings.push_back(w); });
  map->setMap(grid(100, 80, 0.05));
  const fc::CellBox box = costmap.updateMap(0, 0, 0);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("'bad'"), std::string::npos) << warnings[0];
  EXPECT_EQ(box.width(), 100);  // the static layer's bounds were kept
  EXPECT_EQ(box.height(), 80);
  ASSERT_EQ(bad->boxes.size(), 1u);
  EXPECT_EQ(bad->boxes[0].width(), 100);
}

TEST(LayeredCostmap, ADeactivatedLayerLeavesTheMasterAsItWas) {
  Stack st;
  st.map->setMap(grid(60, 60, 0.05, {{10, 10}}));
  st.costmap.updateMap(0, 0, 0);
  const std::vector<uint8_t> before = st.costmap.costmap().costs();
  st.map->deactivate();
  std::string why;
  ASSERT_TRUE(st.map->applyUpdate({30, 30, 2, 2, {100, 100, 100, 100}}, why));
  EXPECT_TRUE(st.costmap.updateMap(0, 0, 0).empty());
  EXPECT_EQ(st.costmap.costmap().costs(), before);
  st.map->activate();  // the change it kept comes in now
  EXPECT_FALSE(st.costmap.updateMap(0, 0, 0).empty());
  EXPECT_EQ(st.costmap.costmap().cost(30, 30), fc::kLethal);
}

TEST(StaticLayer, BadPatchesAreRefusedAndChangeNothing) {
  Stack st;
  st.map->setMap(grid(50, 40, 0.05, {{10, 10}}));
  st.costmap.updateMap(0, 0, 0);
  const std::vector<uint8_t> before = st.costmap.costmap().costs();
  std::string why;
  EXPECT_FALSE(st.map->applyUpdate({45, 10, 10, 2, std::vector<int8_t>(20, 100)}, why));  // sticks out
  EXPECT_NE(why.find("outside"), std::string::npos) << why;
  EXPECT_FALSE(st.map->applyUpdate({5, 5, 4, 4, std::vector<int8_t>(15, 100)}, why));  // 15 values for 16 cells
  EXPECT_NE(why.find("width * height"), std::string::npos) << why;
  EXPECT_FALSE(st.map->applyUpdate({-1, 5, 2, 2, std::vector<int8_t>(4, 100)}, why));
  EXPECT_TRUE(st.costmap.updateMap(0, 0, 0).empty());
  EXPECT_EQ(st.costmap.costmap().costs(), before);
  fc::StaticLayer empty;
  EXPECT_FALSE(empty.applyUpdate({0, 0, 1, 1, {0}}, why));
}

TEST(StaticLayer, InterpretsValuesAsCostmap2dDoes) {
  fc::StaticLayerSettings s;
  fc::StaticLayer trinary(s);
  EXPECT_EQ(trinary.interpret(-1), fc::kNoInformation);
  EXPECT_EQ(trinary.interpret(100), fc::kLethal);
  EXPECT_EQ(trinary.interpret(99), fc::kFreeSpace);
  s.trinary_costmap = false, s.lethal_cost_threshold = 50, s.track_unknown_space = false;
  fc::StaticLayer scaled(s);
  EXPECT_EQ(scaled.interpret(25), 127);
  EXPECT_EQ(scaled.interpret(60), fc::kLethal);
  EXPECT_EQ(scaled.interpret(-1), fc::kFreeSpace);
  s.lethal_cost_threshold = 0;
  EXPECT_THROW(fc::StaticLayer{s}, std::invalid_argument);
}

TEST(StaticLayer, ARotatedMapKeepsItsGeometry) {
  Stack st;
  fm::OccupancyGridData g = grid(40, 20, 0.05, {{30, 10}});
  g.origin = {2.0, 1.0}, g.yaw = M_PI / 2;
  st.map->setMap(g);
  const fc::CellBox box = st.costmap.updateMap(0, 0, 0);
  EXPECT_EQ(box.width(), 40);
  EXPECT_DOUBLE_EQ(st.costmap.costmap().geometry().yaw, M_PI / 2);
  // Cell (30, 10)'s centre: 1.525 m along the grid's x (= map +y) and 0.525 m along its y (= map -x).
  const Eigen::Vector2i c = st.costmap.costmap().geometry().cellOf({2.0 - 0.525, 1.0 + 1.525});
  EXPECT_EQ(c, Eigen::Vector2i(30, 10));
  EXPECT_EQ(st.costmap.costmap().cost(c.x(), c.y()), fc::kLethal);
}

TEST(Footprint, ParsesCostmap2dsFormatAndRefusesMalformedOnes) {
  fc::Polygon p;
  std::string why;
  ASSERT_TRUE(fc::parseFootprint("[[0.3, 0.2], [0.3, -0.2], [-0.3, -0.2], [-0.3, 0.2]]", p, why)) << why;
  EXPECT_NEAR(fc::inscribedRadius(p), 0.2, 1e-12);
  EXPECT_NEAR(fc::circumscribedRadius(p), std::hypot(0.3, 0.2), 1e-12);
  EXPECT_NEAR(fc::inscribedRadius(fc::padFootprint(p, 0.05)), 0.25, 1e-12);
  for (const char* bad : {"[[0.3, 0.2], [0.3, -0.2]]", "[[0.3, 0.2], [0.3], [1, 1]]", "[[a, 0], [1, 0], [0, 1]]",
                          "[[0, 0], [1, 1], [2, 2]]", "[0.3, 0.2, 1, 1, 0, 1]", "[[0, 0], [1, 0], [0, 1]"}) {
    EXPECT_FALSE(fc::parseFootprint(bad, p, why)) << bad;
    EXPECT_FALSE(why.empty());
  }
}

namespace {

// An axis-aligned rectangle, map frame.
fc::Polygon rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

int lethalIn(const fc::Costmap& c, const fc::CellBox& b) {
  int n = 0;
  for (int y = b.y0; y < b.y1; ++y)
    for (int x = b.x0; x < b.x1; ++x) n += c.cost(x, y) == fc::kLethal;
  return n;
}

}  // namespace

TEST(CameraObstacleLayer, AMovedObstacleUpdatesItsOldAndNewPlaceOnlyAndNeverAWall) {
  fc::LayeredCostmap costmap(false);
  auto map = std::make_shared<fc::StaticLayer>();
  auto cams = std::make_shared<fc::CameraObstacleLayer>();
  costmap.addLayer(map, "static");
  costmap.addLayer(cams, "camera_obstacles");
  map->setMap(grid(100, 100, 0.05, {{22, 22}}));  // a wall cell where the box will stand first
  costmap.updateMap(0, 0, 0);
  cams->setObstacle("box", rect(1.0, 1.0, 1.5, 1.25));  // cells 20..29 x 20..24
  const fc::CellBox first = costmap.updateMap(0, 0, 0);
  EXPECT_EQ(lethalIn(costmap.costmap(), {20, 20, 30, 25}), 50);
  EXPECT_LE(first.width() * first.height(), 12 * 7) << "only round the obstacle";
  cams->setObstacle("box", rect(3.0, 3.0, 3.5, 3.25));  // moved
  const fc::CellBox moved = costmap.updateMap(0, 0, 0);
  EXPECT_EQ(lethalIn(costmap.costmap(), {60, 60, 70, 65}), 50) << "at its new place";
  EXPECT_EQ(lethalIn(costmap.costmap(), {20, 20, 30, 25}), 1) << "gone from the old one, but for the wall";
  EXPECT_EQ(costmap.costmap().cost(22, 22), fc::kLethal);
  EXPECT_TRUE(moved.contains(20, 20) && moved.contains(69, 64)) << "old and new place";
  EXPECT_LT(costmap.costmap().cost(10, 80), fc::kLethal);
  cams->removeObstacle("box");
  costmap.updateMap(0, 0, 0);
  EXPECT_EQ(lethalIn(costmap.costmap(), {60, 60, 70, 65}), 0);
  EXPECT_TRUE(costmap.updateMap(0, 0, 0).empty()) << "nothing changed: nothing to update";
}

TEST(CameraObstacleLayer, FillsTheCellsWhoseCentresLieInsideATurnedFootprint) {
  fc::Costmap c(fm::GridGeometry{200, 200, 0.01, {0.0, 0.0}, 0.0}, fc::kFreeSpace);
  const double a = 0.5, h = 0.3;  // a 0.6 m x 0.6 m square turned by 0.5 rad round (1, 1)
  fc::Polygon sq;
  for (int k = 0; k < 4; ++k) {
    const double t = a + k * M_PI / 2;
    sq.emplace_back(1.0 + h * std::sqrt(2.0) * std::cos(t + M_PI / 4), 1.0 + h * std::sqrt(2.0) * std::sin(t + M_PI / 4));
  }
  fc::fillPolygon(c, sq, c.all(), fc::kLethal);
  EXPECT_NEAR(lethalIn(c, c.all()), 3600, 60) << "its area in cells";
  EXPECT_EQ(c.cost(100, 100), fc::kLethal);
  fc::fillPolygon(c, rect(-1.0, -1.0, 5.0, 0.005), {0, 0, 50, 50}, fc::kLethal);
  EXPECT_EQ(lethalIn(c, {0, 0, 200, 1}), 0) << "row 0's centres (y 0.005 m) are not below 0.005";
  fc::fillPolygon(c, rect(-1.0, -1.0, 5.0, 0.006), {0, 0, 50, 50}, fc::kLethal);
  EXPECT_EQ(lethalIn(c, {0, 0, 200, 1}), 50) << "only inside the box given";
}
