#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <nav_msgs/LoadMap.h>
#include <ros/callback_queue.h>
#include <nav_msgs/OccupancyGrid.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/PointCloud2.h>

#include <cmath>
#include <fstream>

#include <visualization_msgs/MarkerArray.h>

#include "fleet_mapping/MapObject.h"
#include "fleet_mapping/SaveMap.h"
#include "fleet_mapping/eval/mapping_run.h"
#include "fleet_mapping/ros/conversions.h"
#include "fleet_mapping/sim/world_loader.h"
#include "rostest_helpers.h"

namespace fm = fleet_mapping;

namespace {

// The bag's clouds (played on /bag/robot1/points) passed on to the mapper from this node, on a thread of its
// own: the mapper maps one cloud source only, so bad clouds can be slipped in between while the clock runs.
class CloudRelay {
 public:
  CloudRelay() {
    nh_.setCallbackQueue(&queue_);
    pub_ = nh_.advertise<sensor_msgs::PointCloud2>("/robot1/camera/depth/points", 10);
    sub_ = nh_.subscribe<sensor_msgs::PointCloud2>("/bag/robot1/points", 10, [this](const auto& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      pub_.publish(m);
      last_stamp_ = m->header.stamp, ++relayed_;
    });
    spinner_.start();
  }
  size_t relayed() {
    std::lock_guard<std::mutex> lock(mutex_);
    return relayed_;
  }
  // Bad clouds stamped like the last good one (TF can place them): each must be refused.
  size_t sendBadClouds() {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::string frame = "robot1/camera_depth_optical_frame";
    std::vector<Eigen::Vector3f> wall(2000);
    for (size_t i = 0; i < wall.size(); ++i) wall[i] = Eigen::Vector3f(-1.0f + 0.001f * i, 0.1f, 0.8f);  // 0.8 m ahead
    sensor_msgs::PointCloud2 no_z = fm::ros_conv::toPointCloud2(wall, frame, last_stamp_);
    no_z.fields.pop_back();
    sensor_msgs::PointCloud2 truncated = fm::ros_conv::toPointCloud2(wall, frame, last_stamp_);
    truncated.data.resize(truncated.data.size() / 2);
    const std::vector<Eigen::Vector3f> nans(2000, Eigen::Vector3f::Constant(NAN)), absurd(2000, Eigen::Vector3f::Constant(1e30f));
    for (const auto& c : {no_z, truncated, fm::ros_conv::toPointCloud2(nans, frame, last_stamp_),
                          fm::ros_conv::toPointCloud2(absurd, frame, last_stamp_)}) {
      pub_.publish(c);
      ros::WallDuration(0.2).sleep();  // the mapper keeps the latest cloud only (queue 1)
    }
    return 4;
  }

 private:
  ros::NodeHandle nh_;
  ros::CallbackQueue queue_;
  ros::AsyncSpinner spinner_{1, &queue_};
  ros::Publisher pub_;
  ros::Subscriber sub_;
  std::mutex mutex_;
  ros::Time last_stamp_;
  size_t relayed_ = 0;
};

CloudRelay* relay = nullptr;

// The mapper's cloud counters from /diagnostics ("skipped: malformed", "skipped: nothing to insert").
std::map<std::string, long> cloudCounters(ros::NodeHandle& nh) {
  std::map<std::string, long> counters;
  auto sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 20, [&](const auto& a) {
    for (const auto& st : a->status)
      for (const auto& kv : st.values)
        if (kv.key.rfind("skipped: ", 0) == 0) counters[kv.key] = std::atol(kv.value.c_str());
  });
  fm_rostest::spinUntil([&] { return counters.size() >= 2; }, 5.0);
  return counters;
}

// /robot1/map as a reader that follows its updates has it, once the bag's clock has stopped for 2 s (the
// replay is over); how many whole maps and updates it took to get there in wholes and updates.
nav_msgs::OccupancyGrid::ConstPtr finalMap(ros::NodeHandle& nh, size_t& wholes, size_t& updates) {
  fm_rostest::MapListener map(nh, "/robot1/map");
  ros::Time clock;
  ros::WallTime clock_moved = ros::WallTime::now();
  auto s2 = nh.subscribe<rosgraph_msgs::Clock>("/clock", 10, [&](const auto& c) {
    if (c->clock > clock) clock = c->clock, clock_moved = ros::WallTime::now();
  });
  fm_rostest::spinUntil([&] { return map.have && !clock.isZero() && (ros::WallTime::now() - clock_moved).toSec() > 2.0; },
                        60.0);
  ros::WallDuration(1.5).sleep();  // the map timer's last tick after the final cloud
  ros::spinOnce();
  wholes = map.wholes, updates = map.updates;
  EXPECT_EQ(map.misfits, 0u) << "updates that did not fit the map they follow";
  return map.have ? boost::make_shared<nav_msgs::OccupancyGrid>(map.map) : nullptr;
}

fm::mapping::MapAccuracy accuracyOf(const nav_msgs::OccupancyGrid& msg) {
  std::string world_path, why;
  ros::NodeHandle("~").getParam("world", world_path);
  const fm::sim::World world = fm::sim::loadWorldFile(world_path);
  fm::OccupancyGridData map;
  EXPECT_TRUE(fm::ros_conv::fromOccupancyGridMsg(msg, map, why)) << why;
  const fm::OccupancyGridData truth = fm::eval::groundTruthGrid(world, map.resolution, 0.05, 0.34, world.findRobot("robot1")->pose);
  return fm::mapping::evaluateMap(map, truth);
}

}  // namespace

TEST(Mapper, RecordedDriveBecomesAMapThatMatchesTheWorldThroughBadInput) {
  ros::NodeHandle nh;
  // Bad clouds while the drive plays (a third of the way in): a cloud without z, one cut short, all-NaN and
  // absurd points, each refused and counted, and the map built around them still matches the world.
  ASSERT_TRUE(fm_rostest::spinUntil([] { return relay->relayed() >= 12; }, 30.0)) << "the bag's clouds never came";
  const size_t bad = relay->sendBadClouds();
  fm_rostest::spinUntil([] { return false; }, 1.5);  // the diagnostics come at 1 Hz
  const auto counters = cloudCounters(nh);
  long refused = 0;
  for (const auto& kv : counters) refused += kv.second;
  EXPECT_GE(counters.count("skipped: malformed") ? counters.at("skipped: malformed") : 0, 2) << "no z, cut short";
  EXPECT_GE(refused, static_cast<long>(bad)) << "a bad cloud was mapped";
  size_t wholes = 0, updates = 0;
  const auto map = finalMap(nh, wholes, updates);
  ASSERT_TRUE(map) << "no /robot1/map published";
  std::printf("replayed drive: %zu clouds relayed, %zu whole maps and %zu tile updates on /robot1/map_updates\n",
              relay->relayed(), wholes, updates);
  EXPECT_GT(updates, 0u) << "the mapper sent no updates";
  EXPECT_EQ(map->header.frame_id, "robot1/map");
  EXPECT_FLOAT_EQ(map->info.resolution, 0.01f);
  const auto a = accuracyOf(*map);
  std::printf("replayed drive: precision %.3f recall %.3f occupied IoU %.3f coverage %.3f\n", a.precision, a.recall,
              a.iou, a.coverage);
  EXPECT_GT(a.mapped_occupied, 500u);
  EXPECT_GT(a.precision, 0.75);
  EXPECT_GT(a.iou, 0.35);

  // Bad service calls: a map file that is not there; saving still works.
  nav_msgs::LoadMap load;
  load.request.map_url = "/nonexistent/map.yaml";
  ASSERT_TRUE(ros::service::call("/robot1/mapper/load_map", load));
  EXPECT_EQ(load.response.result, nav_msgs::LoadMap::Response::RESULT_MAP_DOES_NOT_EXIST);
  fm::SaveMap save;
  save.request.path = ::testing::TempDir() + "/replayed";
  ASSERT_TRUE(ros::service::call("/robot1/mapper/save_map", save)) << "the mapper died";
  EXPECT_TRUE(save.response.success) << save.response.message;
  EXPECT_TRUE(std::ifstream(save.request.path + ".pgm").good());
  // A new reader gets the map whole: the map a reader rebuilt from updates, unchanged by the failed load.
  const auto after = fm_rostest::waitFor<nav_msgs::OccupancyGrid>(nh, "/robot1/map", 5.0);
  ASSERT_TRUE(after);
  ASSERT_EQ(after->info.width, map->info.width);
  EXPECT_EQ(after->data, map->data) << "the map rebuilt from updates differs, or the failed load changed the map";
}

TEST(Mapper, RecognisedObjectsAreKeptInTheMapFrame) {
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<fm::MapObject>("/robot1/objects_in", 2, true);
  fm::MapObject obj;
  obj.name = "watering_can";
  obj.belief = 0.9f;
  obj.pose.header.frame_id = "robot1/odom";  // 1 m ahead of where odometry started
  obj.pose.pose.position.x = 1.0;
  obj.pose.pose.position.z = 0.3;
  obj.pose.pose.orientation.w = 1.0;
  pub.publish(obj);
  visualization_msgs::MarkerArray::ConstPtr got;
  auto sub = nh.subscribe<visualization_msgs::MarkerArray>("/robot1/map_objects", 1, [&](const auto& m) { got = m; });
  fm_rostest::spinUntil([&] { return got && !got->markers.empty(); }, 15.0);
  ASSERT_TRUE(got && !got->markers.empty()) << "no object markers";
  const auto& m = got->markers.front();
  EXPECT_EQ(m.ns, "watering_can");
  EXPECT_EQ(m.header.frame_id, "robot1/map");
  EXPECT_NEAR(m.pose.position.x, 2.5, 0.2);  // the map frame is the world: odom starts at (1.5, 3.0)
  EXPECT_NEAR(m.pose.position.y, 3.0, 0.2);
  EXPECT_GT(m.color.g, m.color.r);  // high belief: green
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "mapper_test");
  ros::NodeHandle nh;
  CloudRelay r;
  relay = &r;
  return RUN_ALL_TESTS();
}
