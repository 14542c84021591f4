// Every shipped config file loads and validates, without a roscore: the same readers the nodes use.
#include <gtest/gtest.h>

#include "fleet_mapping/exploration/explorer_params.h"

#include <cstdio>

#include "fleet_mapping/costmap/costmap_params.h"

#include <filesystem>
#include <yaml-cpp/yaml.h>

#include "fleet_mapping/common/map_file.h"
#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/infrastructure/infrastructure_params.h"
#include "fleet_mapping/mapping/depth_odometry.h"
#include "fleet_mapping/mapping/loop_closure.h"
#include "fleet_mapping/mapping/mapper_params.h"
#include "fleet_mapping/merging/merge_params.h"
#include "fleet_mapping/planning/planner_params.h"
#include "fleet_mapping/recognition/recogniser_params.h"
#include "fleet_mapping/robot/track_command.h"
#include "fleet_mapping/sim/sim_params.h"
#include "fleet_mapping/sim/world_loader.h"
#include "helpers/sim_helpers.h"

namespace fs = fleet_mapping::sim;
using fleet_mapping::YamlParamSource;

namespace {

void readCostmap(const YamlParamSource& p) {
  fleet_mapping::costmap::readStaticLayerSettings(p, "static_layer/");
  fleet_mapping::costmap::readInflationSettings(p, "inflation_layer/");
  double padding = -1.0;
  EXPECT_TRUE(p.get("footprint_padding", padding));
  EXPECT_GE(padding, 0.0);
}

}  // namespace

TEST(ConfigFiles, EveryNodeConfigHasAReaderAndValidates) {
  const std::map<std::string, std::function<void(const YamlParamSource&)>> readers = {
      {"sim.yaml", [](const YamlParamSource& p) { fs::readSimSettings(p); }},
      {"sim_bag.yaml", [](const YamlParamSource& p) { fs::readSimSettings(p); }},
      {"demo_route.yaml", [](const YamlParamSource& p) { EXPECT_GT(fs::readRoute(p).duration(), 0.0); }},
      {"demo_route_robot2.yaml", [](const YamlParamSource& p) { EXPECT_GT(fs::readRoute(p).duration(), 0.0); }},
      {"demo_recognition_route.yaml", [](const YamlParamSource& p) { EXPECT_GT(fs::readRoute(p).duration(), 0.0); }},
      {"cmd_vel_tracks.yaml", [](const YamlParamSource& p) { fleet_mapping::robot::readCmdVelRelaySettings(p); }},
      {"mission.yaml", [](const YamlParamSource& p) { fleet_mapping::planning::readFollowerSettings(p); }},
      {"planner.yaml", [](const YamlParamSource& p) { fleet_mapping::planning::readPlannerSettings(p); }},
      {"merger.yaml",
       [](const YamlParamSource& p) {
         fleet_mapping::merging::readMergeSettings(p);
         fleet_mapping::merging::readMergeNodeSettings(p);
       }},
      {"recogniser.yaml",
       [](const YamlParamSource& p) {
         fleet_mapping::recognition::readSegmentationSettings(p);
         fleet_mapping::recognition::readDescriptorSettings(p);
         fleet_mapping::recognition::readBeliefSettings(p);
       }},
      {"merger_demo.yaml",
       [](const YamlParamSource& p) {
         fleet_mapping::merging::readMergeNodeSettings(p);
         EXPECT_TRUE(fleet_mapping::merging::readInitialPose(p, "robot2"));
       }},
      {"merger_office.yaml",
       [](const YamlParamSource& p) {
         fleet_mapping::merging::readMergeNodeSettings(p);
         EXPECT_TRUE(fleet_mapping::merging::readInitialPose(p, "robot2"));
       }},
      {"merger_willow.yaml",
       [](const YamlParamSource& p) {
         fleet_mapping::merging::readMergeNodeSettings(p);
         EXPECT_TRUE(fleet_mapping::merging::readInitialPose(p, "robot3"));
       }},
      {"costmap.yaml", readCostmap},
      {"exploration.yaml",
       [](const YamlParamSource& p) {
         EXPECT_TRUE(fleet_mapping::exploration::readExplorerSettings(p).rrt);
         std::vector<std::string> robots;
         EXPECT_TRUE(p.get("robots", robots));
         EXPECT_EQ(robots.size(), 2u);
       }},
      {"costmap_cameras.yaml",
       [](const YamlParamSource& p) {
         readCostmap(p);
         std::string topic;
         EXPECT_TRUE(p.get("camera_layer/obstacles_topic", topic));
         EXPECT_EQ(topic, "/obstacles");
       }},
      {"infrastructure.yaml",
       [](const YamlParamSource& p) {
         namespace fi = fleet_mapping::infrastructure;
         fi::readLocatorSettings(p);
         EXPECT_EQ(fi::readTrackerSettings(p).time_threshold, 60.0);
         fi::readMapEditSettings(p);
       }},
      {"depth_odometry.yaml",
       [](const YamlParamSource& p) {
         const auto s = fleet_mapping::mapping::readDepthOdometrySettings(p);
         EXPECT_EQ(s.map.max_range, s.matcher.max_range);  // hits mapped as far as they are matched
       }},
      {"mapper.yaml",
       [](const YamlParamSource& p) {
         fleet_mapping::mapping::readMapperSettings(p);
         fleet_mapping::mapping::readMatcherSettings(p);
         EXPECT_TRUE(fleet_mapping::mapping::readLoopClosureSettings(p).matcher.score_over_all_points);
       }},
  };
  size_t checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(fm_test::sourcePath("config"))) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string name = entry.path().filename().string();
    ASSERT_TRUE(readers.count(name)) << "config/" << name << " has no reader in this test";
    EXPECT_NO_THROW(readers.at(name)(YamlParamSource::fromFile(entry.path().string()))) << name;
    ++checked;
  }
  EXPECT_GE(checked, 1u);
}

// A world built on a real plan in ../shared/data (willow_offices) is skipped, loudly, on a clone without it.
TEST(ConfigFiles, EveryWorldLoads) {
  size_t checked = 0;
  const bool shared = !fm_test::readFile(fm_test::sourcePath("../shared/data/SOURCES.md")).empty();
  for (const auto& entry : std::filesystem::directory_iterator(fm_test::sourcePath("config/worlds"))) {
    if (!shared && fm_test::readFile(entry.path().string()).find("shared/data/") != std::string::npos) {
      std::printf("SKIPPED: %s needs ../shared/data, which is not beside this clone\n", entry.path().c_str());
      continue;
    }
    EXPECT_NO_THROW(fs::loadWorldFile(entry.path().string())) << entry.path();
    ++checked;
  }
  EXPECT_GE(checked, 1u);
}

// The building maps shipped for robots localised on them (config/maps, made by world_map from the worlds).
TEST(ConfigFiles, EveryMapLoadsAndHasWalls) {
  size_t checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(fm_test::sourcePath("config/maps"))) {
    if (entry.path().extension() != ".yaml") continue;
    const fleet_mapping::OccupancyGridData m = fleet_mapping::loadMapFile(entry.path().string());
    EXPECT_GT(std::count_if(m.data.begin(), m.data.end(), [](int8_t v) { return v >= 50; }), 100) << entry.path();
    ++checked;
  }
  EXPECT_GE(checked, 1u);
}

// rviz reads its config as YAML and falls back to an empty view, silently, when it does not parse (a display name
// with ": " in it did that to config/fleet.rviz); every rviz config must parse and have displays.
TEST(ConfigFiles, EveryRvizConfigParsesWithDisplays) {
  size_t checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(fm_test::sourcePath("config"))) {
    if (entry.path().extension() != ".rviz") continue;
    YAML::Node root;
    ASSERT_NO_THROW(root = YAML::LoadFile(entry.path().string())) << entry.path();
    EXPECT_GE(root["Visualization Manager"]["Displays"].size(), 2u) << entry.path();
    ++checked;
  }
  EXPECT_GE(checked, 5u);
}

TEST(ConfigFiles, BadValuesAreRefusedWithTheirName) {
  try {
    fs::readSimSettings(YamlParamSource::fromText("camera: {width: 0}\n"));
    FAIL() << "expected an error";
  } catch (const fleet_mapping::SettingsError& e) {
    EXPECT_NE(std::string(e.what()).find("width"), std::string::npos) << e.what();
  }
  EXPECT_THROW(fs::readSimSettings(YamlParamSource::fromText("base: {turn_slip: 0.5}\n")), fleet_mapping::SettingsError);
  EXPECT_THROW(fs::readSimSettings(YamlParamSource::fromText("camera: {hfov_deg: wide}\n")),
               fleet_mapping::SettingsError);
}

TEST(ConfigFiles, ValuesInTheFileReachTheSettings) {
  const fs::SimSettings s = fs::readSimSettings(YamlParamSource::fromText("seed: 9\ncamera: {width: 160, height: 120}\n"));
  EXPECT_EQ(s.seed, 9u);
  EXPECT_EQ(s.camera.width, 160);
  EXPECT_EQ(s.camera.height, 120);
  EXPECT_DOUBLE_EQ(s.camera.hfov_deg, 57.0);  // default kept
}
