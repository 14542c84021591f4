// A mapper's saved state (what a restarted mapper resumes from): saved and read back whole; nothing saved is not an
// error; a damaged file is one, named.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "fleet_mapping/common/map_file.h"
#include "fleet_mapping/mapping/mapper_state_file.h"

namespace fm = fleet_mapping;
using fm::mapping::MapperState;

namespace {

std::string tmpBase(const std::string& name) { return ::testing::TempDir() + "/mapper_state/" + name; }

MapperState someState() {
  MapperState s;
  s.map.width = 40, s.map.height = 30, s.map.resolution = 0.01;
  s.map.origin = {-0.2, 0.35};
  s.map.data.assign(s.map.cells(), -1);
  for (int x = 5; x < 35; ++x) s.map.data[10 * 40 + x] = 100, s.map.data[11 * 40 + x] = 0;
  s.objects.push_back({"watering_can", Eigen::Vector3d(0.1, 0.2, 0.3), 0.8});
  s.map_to_odom = {1.361, 2.647, 0.09};
  return s;
}

}  // namespace

TEST(MapperStateFile, SavedStateComesBackWhole) {
  const MapperState s = someState();
  fm::mapping::saveMapperState(s, tmpBase("whole"));  // the directory is made
  const auto back = fm::mapping::loadMapperState(tmpBase("whole"));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->map.width, s.map.width);
  EXPECT_EQ(back->map.height, s.map.height);
  EXPECT_EQ(back->map.data, s.map.data);
  EXPECT_NEAR(back->map.origin.x(), -0.2, 1e-6);
  ASSERT_EQ(back->objects.size(), 1u);
  EXPECT_EQ(back->objects[0].name, "watering_can");
  EXPECT_NEAR(back->map_to_odom.x, 1.361, 1e-6);
  EXPECT_NEAR(back->map_to_odom.y, 2.647, 1e-6);
  EXPECT_NEAR(back->map_to_odom.yaw, 0.09, 1e-6);
}

TEST(MapperStateFile, NothingSavedIsNoState) {
  EXPECT_FALSE(fm::mapping::loadMapperState(tmpBase("never_saved")));
}

TEST(MapperStateFile, ADamagedCorrectionIsAnErrorNamingItsFile) {
  fm::mapping::saveMapperState(someState(), tmpBase("damaged"));
  std::ofstream(tmpBase("damaged") + "_state.yaml") << "map_to_odom: [1.0, .nan, 0.0]\n";
  try {
    fm::mapping::loadMapperState(tmpBase("damaged"));
    FAIL() << "a non-finite correction was accepted";
  } catch (const fm::MapFileError& e) {
    EXPECT_NE(std::string(e.what()).find("damaged_state.yaml"), std::string::npos) << e.what();
  }
}

// Found by fuzz_mapper_state: an objects file that is one scalar made yaml-cpp throw BadSubscript past the loader.
TEST(MapperStateFile, AnObjectsFileThatIsNotAMappingIsAnErrorNamingItsFile) {
  fm::mapping::saveMapperState(someState(), tmpBase("scalar_objects"));
  std::ofstream(tmpBase("scalar_objects") + "_objects.yaml") << "just a scalar\n";
  try {
    fm::mapping::loadMapperState(tmpBase("scalar_objects"));
    FAIL() << "a scalar objects file was accepted";
  } catch (const fm::MapFileError& e) {
    EXPECT_NE(std::string(e.what()).find("scalar_objects_objects.yaml"), std::string::npos) << e.what();
  }
}
