// costmap_node on a recorded drive: the whole costmap, then updates of a box only; every wall of the mapper's
// map is lethal in the costmap and its neighbours inscribed; and fleet_mapping::InflationLayer loads by name.
#include <gtest/gtest.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <nav_msgs/OccupancyGrid.h>
#include <pluginlib/class_loader.hpp>
#include <ros/ros.h>

#include <cmath>

#include "fleet_mapping/costmap/layered_costmap.h"
#include "fleet_mapping/costmap/static_layer.h"
#include "rostest_helpers.h"

namespace fc = fleet_mapping::costmap;

namespace {

struct WallCheck {
  int walls = 0, wrong = 0;
};

// The map's walls are lethal in the costmap; the cell beside each is at least inscribed (the map may have grown
// since: cells are matched by position).
WallCheck checkWalls(const nav_msgs::OccupancyGrid& ref, const nav_msgs::OccupancyGrid& costmap) {
  WallCheck out;
  const double res = ref.info.resolution;
  const int dx = static_cast<int>(std::lround((ref.info.origin.position.x - costmap.info.origin.position.x) / res));
  const int dy = static_cast<int>(std::lround((ref.info.origin.position.y - costmap.info.origin.position.y) / res));
  const int w = ref.info.width, cw = costmap.info.width, ch = costmap.info.height;
  for (int y = 0; y < static_cast<int>(ref.info.height); ++y)
    for (int x = 0; x < w; ++x) {
      const int cx = x + dx, cy = y + dy;
      if (ref.data[y * w + x] < 50 || cx < 0 || cy < 0 || cx + 1 >= cw || cy >= ch) continue;
      ++out.walls;
      out.wrong += costmap.data[cy * cw + cx] != 100 || costmap.data[cy * cw + cx + 1] < 99;
    }
  return out;
}

}  // namespace

TEST(Costmap, PublishesTheWholeCostmapThenChangedBoxes) {
  ros::NodeHandle nh;
  // Both as a reader has them: whole, then kept current with every update.
  fm_rostest::MapListener costmaps(nh, "costmap"), maps(nh, "map");
  ASSERT_TRUE(fm_rostest::spinUntil([&] { return costmaps.updates >= 3 && maps.have; }, 40.0))
      << costmaps.updates << " costmap_updates";
  // The map as it is now against the costmap as it is now: the costmap runs at 5 Hz, the map's updates at 1 Hz,
  // and a whole new map (the mapped area grew) reaches the costmap a cycle later. Up to three looks, 2 s apart.
  WallCheck check;
  for (int look = 0; look < 3 && (look == 0 || check.wrong >= check.walls / 20); ++look) {
    fm_rostest::spinUntil([] { return false; }, 2.0);
    check = checkWalls(maps.map, costmaps.map);
    std::printf("look %d: costmap %zu whole, %zu updates; map %zu whole, %zu updates; %d of %d walls wrong\n", look,
                costmaps.wholes, costmaps.updates, maps.wholes, maps.updates, check.wrong, check.walls);
  }
  EXPECT_EQ(costmaps.misfits, 0u) << "updates that do not fit the costmap";
  EXPECT_EQ(maps.misfits, 0u) << "map updates that do not fit the map";
  EXPECT_EQ(costmaps.map.header.frame_id, "robot1/map");
  ASSERT_EQ(maps.map.info.resolution, costmaps.map.info.resolution);
  EXPECT_GT(check.walls, 100);
  EXPECT_LT(check.wrong, check.walls / 20) << check.wrong << " of " << check.walls
                                           << " walls not lethal with an inscribed neighbour";
}

TEST(Costmap, ALayerLoadsByNameThroughPluginlib) {
  pluginlib::ClassLoader<fc::Layer> loader("fleet_mapping", "fleet_mapping::costmap::Layer");
  std::shared_ptr<fc::Layer> inflation(loader.createUniqueInstance("fleet_mapping::InflationLayer"));
  ASSERT_TRUE(inflation);
  EXPECT_TRUE(inflation->inflates());
  fc::LayeredCostmap layered;
  auto map = std::make_shared<fc::StaticLayer>();
  layered.addLayer(inflation, "plugin_check");  // reads ~plugin_check/*: radius 0.2 m
  layered.addLayer(map, "static");
  layered.setFootprint({{0.05, 0.05}, {-0.05, 0.05}, {-0.05, -0.05}, {0.05, -0.05}});
  fleet_mapping::OccupancyGridData g;
  g.width = g.height = 20, g.resolution = 0.05;
  g.data.assign(400, 0);
  g.data[10 * 20 + 10] = 100;
  map->setMap(g);
  layered.updateMap(0, 0, 0);
  EXPECT_EQ(layered.costmap().cost(10, 10), fc::kLethal);
  EXPECT_GT(layered.costmap().cost(13, 10), 0);   // 0.15 m: inside its 0.2 m radius
  EXPECT_EQ(layered.costmap().cost(15, 10), 0);   // 0.25 m: beyond it (the default 0.55 m would reach)
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "costmap_test");
  return RUN_ALL_TESTS();
}
