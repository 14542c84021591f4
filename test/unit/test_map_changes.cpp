// The mapper's map updates: the changed tiles, merged into runs along a tile row, rebuild the new map from the
// old one exactly; a new geometry asks for the whole map; a reader refuses a patch that does not fit.
#include <gtest/gtest.h>

#include <random>

#include "fleet_mapping/common/map_changes.h"

namespace fm = fleet_mapping;

namespace {

fm::OccupancyGridData grid(int w, int h) {
  fm::OccupancyGridData g;
  g.width = w, g.height = h, g.resolution = 0.01;
  g.data.assign(static_cast<size_t>(w) * h, -1);
  return g;
}

}  // namespace

TEST(MapChanges, ChangedTilesRebuildTheNewMapExactly) {
  fm::MapChanges changes(16, 100);
  fm::OccupancyGridData map = grid(100, 70);  // not a whole number of tiles either way
  EXPECT_TRUE(changes.take(map).whole);
  const fm::OccupancyGridData before = map;
  std::mt19937 rng(5);
  for (int k = 0; k < 12; ++k)  // below the first two tile rows
    map.data[32 * 100 + rng() % (38 * 100)] = static_cast<int8_t>(rng() % 101);
  map.data[99 + 69 * 100] = 100;  // the last cell: a partial tile in both directions
  map.data[17] = 0, map.data[33] = 0;  // tiles 1 and 2 of the first row: one run
  const fm::MapDelta d = changes.take(map);
  ASSERT_FALSE(d.whole);
  ASSERT_FALSE(d.patches.empty());
  EXPECT_LT(d.cells(), map.data.size() / 2) << "only changed tiles go out";
  fm::OccupancyGridData rebuilt = before;
  std::string why;
  for (const fm::GridPatch& p : d.patches) {
    EXPECT_EQ(p.x % 16, 0);
    EXPECT_EQ(p.y % 16, 0);
    ASSERT_TRUE(fm::applyPatch(rebuilt, p, why)) << why;
  }
  EXPECT_EQ(rebuilt.data, map.data);
  const bool merged = std::any_of(d.patches.begin(), d.patches.end(), [](const auto& p) { return p.y == 0 && p.x == 16 && p.width == 32; });
  EXPECT_TRUE(merged) << "adjacent changed tiles of a row go as one patch";
  EXPECT_TRUE(changes.take(map).patches.empty()) << "nothing changed since";
}

TEST(MapChanges, AtMostMaxPatchesStillRebuildTheMap) {
  fm::MapChanges changes(16, 3);
  fm::OccupancyGridData map = grid(160, 160);
  changes.take(map);
  const fm::OccupancyGridData before = map;
  for (int k = 0; k < 10; ++k) map.data[static_cast<size_t>(k * 16 + 3) * 160 + (k * 37) % 160] = 100;  // 10 tiles apart
  map.data[5 * 160 + 150] = 0, map.data[5 * 160 + 130] = 0;  // two near each other: merged first
  const fm::MapDelta d = changes.take(map);
  EXPECT_EQ(d.patches.size(), 3u);
  fm::OccupancyGridData rebuilt = before;
  std::string why;
  for (const fm::GridPatch& p : d.patches) ASSERT_TRUE(fm::applyPatch(rebuilt, p, why)) << why;
  EXPECT_EQ(rebuilt.data, map.data);
}

TEST(MapChanges, ANewGeometryIsSentWhole) {
  fm::MapChanges changes;
  fm::OccupancyGridData map = grid(128, 128);
  changes.take(map);
  fm::OccupancyGridData grown = grid(192, 128);
  EXPECT_TRUE(changes.take(grown).whole);
  grown.origin.x() -= 0.64;
  EXPECT_TRUE(changes.take(grown).whole);
  changes.forget();
  EXPECT_TRUE(changes.take(grown).whole);
}

TEST(MapChanges, APatchThatDoesNotFitIsRefusedAndChangesNothing) {
  fm::OccupancyGridData map = grid(20, 10);
  const fm::OccupancyGridData before = map;
  std::string why;
  EXPECT_FALSE(fm::applyPatch(map, {15, 5, 10, 2, std::vector<int8_t>(20, 0)}, why));
  EXPECT_NE(why.find("outside"), std::string::npos) << why;
  EXPECT_FALSE(fm::applyPatch(map, {0, 0, 4, 4, std::vector<int8_t>(15, 0)}, why));
  EXPECT_NE(why.find("15 cells"), std::string::npos) << why;
  EXPECT_EQ(map.data, before.data);
}
