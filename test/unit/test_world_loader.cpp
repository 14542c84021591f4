#include <gtest/gtest.h>

#include <fstream>

#include "fleet_mapping/sim/world_loader.h"
#include "helpers/sim_helpers.h"

namespace fs = fleet_mapping::sim;

namespace {
// The message a malformed world produces (empty when it parses).
std::string errorOf(const std::string& yaml) {
  try {
    fs::parseWorld(yaml, "w.yaml", ".");
  } catch (const fs::WorldError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(WorldLoader, ShippedOfficeWorldHasEverything) {
  const fs::World w = fs::loadWorldFile(fm_test::sourcePath("config/worlds/office.yaml"));
  EXPECT_EQ(w.name, "office");
  EXPECT_EQ(w.robots.size(), 3u);  // robot3 for three-robot exploration
  EXPECT_TRUE(w.findRobot("robot3"));
  EXPECT_EQ(w.objects.size(), 3u);
  size_t legs = 0, walls = 0;
  for (const auto& p : w.prisms) {
    legs += p.label.find("/leg") != std::string::npos;
    walls += p.label == "wall";
  }
  EXPECT_EQ(legs, 8u);  // two tables
  EXPECT_EQ(walls, 7u);
}

TEST(WorldLoader, TableIsATopOnFourLegs) {
  const fs::World w = fm_test::worldFromYaml("tables: [{name: t, center: [1, 2], size: [1.2, 0.8], height: 0.7}]\n");
  ASSERT_EQ(w.prisms.size(), 5u);
  EXPECT_NEAR(w.prisms[0].zmin, 0.66, 1e-12);
  EXPECT_NEAR(w.prisms[1].zmax, 0.66, 1e-12);
  EXPECT_NEAR(std::abs(w.prisms[1].center.x() - 1.0), 0.575, 1e-12);
}

TEST(WorldLoader, MissingFieldIsNamedWithItsLine) {
  const std::string e = errorOf("name: x\nwalls:\n  - {from: [0, 0], to: [1, 0]}\n  - {from: [0, 0]}\n");
  EXPECT_NE(e.find("w.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("walls[1].to"), std::string::npos) << e;
  EXPECT_NE(e.find("missing"), std::string::npos) << e;
}

TEST(WorldLoader, WrongTypesAreNamed) {
  EXPECT_NE(errorOf("walls: [{from: [0, a], to: [1, 0]}]").find("walls[0].from[1]: expected a finite number"),
            std::string::npos);
  EXPECT_NE(errorOf("walls: [{from: [0, 0, 0], to: [1, 0]}]").find("expected a list of 2 numbers"),
            std::string::npos);
  EXPECT_NE(errorOf("walls: {from: 1}").find("walls: expected a list"), std::string::npos);
  EXPECT_NE(errorOf("cylinders: [{center: [0, 0], radius: -1, height: 1}]").find("cylinders[0].radius: must be > 0"),
            std::string::npos);
}

TEST(WorldLoader, TyposAndUnknownShapesAreRefused) {
  const std::string typo = errorOf("name: x\nboxes:\n  - {center: [0, 0], size: [1, 1, 1], yaww: 3}\n");
  EXPECT_NE(typo.find("w.yaml:3: boxes[0].yaww: unknown field"), std::string::npos) << typo;
  EXPECT_NE(errorOf("objects: [{name: a, shape: sphere, center: [0, 0]}]").find("unknown shape 'sphere'"),
            std::string::npos);
  EXPECT_NE(errorOf("wals: []").find("wals: unknown field"), std::string::npos);
}

TEST(WorldLoader, RobotsNeedUniqueValidNames) {
  EXPECT_NE(errorOf("robots: [{name: r1, pose: [0, 0, 0]}, {name: r1, pose: [1, 0, 0]}]").find("duplicate robot"),
            std::string::npos);
  EXPECT_NE(errorOf("robots: [{name: 1robot, pose: [0, 0, 0]}]").find("not a valid ROS name"), std::string::npos);
}

TEST(WorldLoader, InvalidYamlReportsItsLine) {
  const std::string e = errorOf("name: x\nwalls: [\n  {from: [0, 0], to: [1, 0]\n");
  EXPECT_NE(e.find("not valid YAML"), std::string::npos) << e;
  EXPECT_NE(errorOf("name: x\nmap_image: {image: nothing_here.pgm}\n").find("cannot read image"), std::string::npos);
  EXPECT_THROW(fs::loadWorldFile("/nonexistent/world.yaml"), fs::WorldError);
}

TEST(WorldLoader, InfrastructureCamerasAreRead) {
  const fs::World w = fm_test::worldFromYaml("cameras: [{name: cam1, position: [1, 2, 3], rpy: [0, 0.5, 0]}]\n");
  ASSERT_EQ(w.cameras.size(), 1u);
  EXPECT_DOUBLE_EQ(w.cameras[0].position.z(), 3.0);
  EXPECT_DOUBLE_EQ(w.cameras[0].rpy.y(), 0.5);
}

TEST(WorldLoader, MapImageWallsFromRealWillowMap) {
  const std::string map = fm_test::sourcePath("../shared/data/maps/willow/navigation_stage_willow-full-0.05.pgm");
  if (fm_test::readFile(map).empty()) GTEST_SKIP() << "../shared/data not present: " << map;
  const fs::World w =
      fm_test::worldFromYaml("map_image: {image: " + map + ", resolution: 0.05, origin: [0, 0], height: 2.0}\n");
  EXPECT_EQ(w.grid_walls.width(), 1165);
  EXPECT_EQ(w.grid_walls.height(), 945);
  size_t occupied = 0;
  for (int y = 0; y < w.grid_walls.height(); ++y)
    for (int x = 0; x < w.grid_walls.width(); ++x) occupied += w.grid_walls.occupiedCell(x, y);
  EXPECT_GT(occupied, 10000u);  // a building's walls, not an empty or all-black image
  EXPECT_LT(occupied, 1165u * 945u / 4);
}

// The larger exploration world is a crop of this plan: the crop's size, its walls where the full image has them,
// and a crop outside the image refused.
TEST(WorldLoader, MapImageCropOfTheRealWillowMap) {
  const std::string map = fm_test::sourcePath("../shared/data/maps/willow/navigation_stage_willow-full-0.05.pgm");
  if (fm_test::readFile(map).empty()) GTEST_SKIP() << "../shared/data not present: " << map;
  const std::string head = "map_image: {image: " + map + ", resolution: 0.05, occupied_below: 206";
  const fs::World full = fm_test::worldFromYaml(head + "}\n");
  const fs::World part = fm_test::worldFromYaml(head + ", crop: [160, 30, 300, 200]}\n");
  ASSERT_EQ(part.grid_walls.width(), 300);
  ASSERT_EQ(part.grid_walls.height(), 200);
  size_t differ = 0, walls = 0;
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 300; ++x) {  // crop row r from the top is grid row 199 - r; the full grid's row 944 - (30 + r)
      const bool a = part.grid_walls.occupiedCell(x, y), b = full.grid_walls.occupiedCell(160 + x, 945 - 30 - 200 + y);
      differ += a != b, walls += a;
    }
  EXPECT_EQ(differ, 0u);
  EXPECT_GT(walls, 1000u);
  EXPECT_NE(errorOf("name: x\n" + head + ", crop: [1000, 0, 300, 200]}\n").find("must lie inside"), std::string::npos);
}

// Walls from a map image through the package's one map-image loader: a pixel darker than occupied_below is a
// wall; crop counts pixels from the image's top left; the image's top row is the grid's last.
TEST(WorldLoader, MapImageWallsFollowOccupiedBelowAndCrop) {
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream pgm(dir + "/walls.pgm", std::ios::binary);
    pgm << "P5\n4 3\n255\n";
    const unsigned char px[12] = {0, 205, 206, 254,  //
                                  254, 254, 254, 254,  //
                                  254, 254, 254, 100};
    pgm.write(reinterpret_cast<const char*>(px), sizeof px);
  }
  const fs::World w = fs::parseWorld("map_image: {image: walls.pgm, resolution: 0.5, occupied_below: 206}\n", "w.yaml", dir);
  ASSERT_EQ(w.grid_walls.width(), 4);
  ASSERT_EQ(w.grid_walls.height(), 3);
  EXPECT_TRUE(w.grid_walls.occupiedCell(0, 2));   // 0, top row
  EXPECT_TRUE(w.grid_walls.occupiedCell(1, 2));   // 205 < 206
  EXPECT_FALSE(w.grid_walls.occupiedCell(2, 2));  // 206 is not below 206
  EXPECT_TRUE(w.grid_walls.occupiedCell(3, 0));   // 100, bottom row
  EXPECT_FALSE(w.grid_walls.occupiedCell(3, 1));
  const fs::World c = fs::parseWorld(  // the bottom-right 2 x 2 pixels
      "map_image: {image: walls.pgm, resolution: 0.5, occupied_below: 150, crop: [2, 1, 2, 2]}\n", "w.yaml", dir);
  ASSERT_EQ(c.grid_walls.width(), 2);
  ASSERT_EQ(c.grid_walls.height(), 2);
  EXPECT_TRUE(c.grid_walls.occupiedCell(1, 0));  // the 100 pixel, bottom right
  EXPECT_FALSE(c.grid_walls.occupiedCell(0, 0));
  EXPECT_FALSE(c.grid_walls.occupiedCell(0, 1));
  EXPECT_FALSE(c.grid_walls.occupiedCell(1, 1));
  EXPECT_NE(errorOf("map_image: {image: missing.pgm}\n").find("map_image.image"), std::string::npos);
}
