#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "fleet_mapping/common/map_file.h"
#include "helpers/sim_helpers.h"

using fleet_mapping::loadMapFile;
using fleet_mapping::MapFileError;
using fleet_mapping::OccupancyGridData;
using fleet_mapping::saveMapFile;

namespace {
std::string tmpBase(const std::string& name) { return ::testing::TempDir() + "/" + name; }
}  // namespace

TEST(MapFile, SaveThenLoadKeepsCellsOriginAndResolution) {
  OccupancyGridData g;
  g.width = 7;
  g.height = 5;
  g.resolution = 0.01;
  g.origin = Eigen::Vector2d(-1.25, 3.5);
  g.data.assign(35, -1);
  g.data[0] = 100;      // bottom-left: occupied
  g.data[6] = 0;        // bottom-right: free
  g.data[34] = 100;     // top-right
  const std::string yaml = saveMapFile(g, tmpBase("roundtrip"));
  const OccupancyGridData back = loadMapFile(yaml);
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_DOUBLE_EQ(back.resolution, 0.01);
  EXPECT_NEAR(back.origin.x(), -1.25, 1e-9);
  EXPECT_NEAR(back.origin.y(), 3.5, 1e-9);
  EXPECT_EQ(back.data, g.data);
}

TEST(MapFile, ReadsARealMapServerMap) {
  const std::string yaml = fm_test::sourcePath("../shared/data/maps/upenn_levine/levinelobby.yaml");
  if (fm_test::readFile(yaml).empty()) GTEST_SKIP() << "../shared/data not present: " << yaml;
  const OccupancyGridData g = loadMapFile(yaml);
  EXPECT_EQ(g.width, 692);
  EXPECT_EQ(g.height, 836);
  EXPECT_DOUBLE_EQ(g.resolution, 0.05);
  size_t occupied = 0, free = 0;
  for (int8_t v : g.data) occupied += v == 100, free += v == 0;
  EXPECT_GT(occupied, 1000u);
  EXPECT_GT(free, 10000u);
}

TEST(MapFile, BadFilesNameTheProblem) {
  const std::string base = tmpBase("bad");
  std::ofstream(base + ".yaml") << "image: nothing.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  EXPECT_THROW(loadMapFile(base + ".yaml"), MapFileError);
  std::ofstream(base + "2.yaml") << "image: x.pgm\norigin: [0, 0, 0]\n";
  try {
    loadMapFile(base + "2.yaml");
    FAIL();
  } catch (const MapFileError& e) {
    EXPECT_NE(std::string(e.what()).find("resolution"), std::string::npos);
  }
  EXPECT_THROW(loadMapFile("/nonexistent.yaml"), MapFileError);
  std::ofstream(base + "4.yaml") << "just a line of text\n";  // a scalar, not a mapping (found by fuzz_map_file)
  try {
    loadMapFile(base + "4.yaml");
    FAIL();
  } catch (const MapFileError& e) {
    EXPECT_NE(std::string(e.what()).find("not a YAML mapping"), std::string::npos) << e.what();
  }
  OccupancyGridData empty;
  EXPECT_THROW(saveMapFile(empty, base + "3"), MapFileError);
}

TEST(MapFile, ARotatedOriginLoadsAsMapServerLoadsIt) {
  OccupancyGridData g;
  g.width = 3, g.height = 2, g.resolution = 0.05;
  g.data.assign(6, 0);
  const std::string yaml = saveMapFile(g, tmpBase("rotated"));
  {
    std::ofstream out(yaml);  // a published map's yaml: origin with a yaw of 3.14
    out << "image: rotated.pgm\nresolution: 0.05\norigin: [1.0, 2.0, 3.14]\nnegate: 0\n"
        << "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  }
  const OccupancyGridData back = loadMapFile(yaml);
  EXPECT_DOUBLE_EQ(back.yaw, 3.14);
  EXPECT_EQ(back.width, 3);
  const std::string again = saveMapFile(back, tmpBase("rotated_again"));  // and it is kept when saved
  EXPECT_DOUBLE_EQ(loadMapFile(again).yaw, 3.14);
}
