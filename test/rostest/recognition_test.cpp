// Records an object with one robot's recogniser and finds it with another's, from the other side.
#include <geometry_msgs/PointStamped.h>
#include <gtest/gtest.h>
#include <std_srvs/Trigger.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "fleet_mapping/MapObject.h"
#include "fleet_mapping/ObjectName.h"
#include "fleet_mapping/sim/world_loader.h"
#include "rostest_helpers.h"

namespace fm = fleet_mapping;

namespace {

// Calls a query service until it answers with success (the recogniser needs a frame first) or wall_seconds
// pass (several calls: not for services that change anything).
template <class S>
bool queryUntilSuccess(const std::string& name, S& srv, double wall_seconds) {
  return fm_rostest::spinUntil([&] { return ros::service::call(name, srv) && srv.response.success; }, wall_seconds);
}

Eigen::Vector3d objectPosition(const fm::sim::World& world, const std::string& name) {
  for (const auto& o : world.objects)
    if (o.name == name) return o.position;
  ADD_FAILURE() << "no " << name << " in the world";
  return Eigen::Vector3d::Zero();
}

}  // namespace

TEST(Recognition, AnObjectRecordedFromOneSideIsFoundFromTheOtherWithin5cm) {
  ros::NodeHandle nh, pnh("~");
  const fm::sim::World world = fm::sim::loadWorldFile(pnh.param<std::string>("world", ""));
  const Eigen::Vector3d bin = objectPosition(world, "bin"), crate = objectPosition(world, "crate");

  std_srvs::Trigger list;
  ASSERT_TRUE(queryUntilSuccess("robot3/recogniser/list_clusters", list, 40.0)) << list.response.message;
  std::printf("robot3 sees:\n%s", list.response.message.c_str());
  std_srvs::Trigger next;  // away from the largest cluster (the bin), then back to it by a click on the bin
  ASSERT_TRUE(ros::service::call("robot3/recogniser/select_next", next) && next.response.success) << next.response.message;
  ros::Publisher click = nh.advertise<geometry_msgs::PointStamped>("/clicked_point", 1, true);
  geometry_msgs::PointStamped p;
  p.header.frame_id = "robot3/map", p.header.stamp = ros::Time::now();
  p.point.x = bin.x(), p.point.y = bin.y(), p.point.z = 0.2;
  click.publish(p);
  ros::WallDuration(1.0).sleep();
  ASSERT_TRUE(ros::service::call("robot3/recogniser/list_clusters", list)) << "list_clusters";
  std::printf("robot3 after select_next and a click on the bin:\n%s", list.response.message.c_str());
  fm::ObjectName record;
  record.request.name = "bin";
  ASSERT_TRUE(ros::service::call("robot3/recogniser/record", record) && record.response.success) << record.response.message;
  std::printf("robot3: %s\n", record.response.message.c_str());
  std_srvs::Trigger reload;
  ASSERT_TRUE(ros::service::call("robot4/recogniser/reload", reload)) << "robot4 has no reload service";
  std::printf("robot4 reloaded: %s\n", reload.response.message.c_str());
  ASSERT_EQ(reload.response.message.rfind("1 views of 1 objects", 0), 0u) << reload.response.message;

  fm::MapObject::ConstPtr placed;
  bool crate_taken = false;
  ros::Subscriber sub = nh.subscribe<fm::MapObject>("robot4/objects_in", 20, [&](const fm::MapObject::ConstPtr& o) {
    const Eigen::Vector3d at(o->pose.pose.position.x, o->pose.pose.position.y, 0.0);
    if ((at - crate).head<2>().norm() < 0.3) crate_taken = true;
    if (o->name == "bin" && o->belief >= 0.5 && (at - bin).head<2>().norm() < 0.3) placed = o;
  });
  ASSERT_TRUE(fm_rostest::spinUntil([&] { return static_cast<bool>(placed); }, 30.0)) << "robot4 never placed the bin";
  const double error = std::hypot(placed->pose.pose.position.x - bin.x(), placed->pose.pose.position.y - bin.y());
  std::printf("robot4 placed '%s' (belief %.2f) at (%.3f, %.3f) in %s: %.3f m from the truth (%.2f, %.2f)\n",
              placed->name.c_str(), placed->belief, placed->pose.pose.position.x, placed->pose.pose.position.y,
              placed->pose.header.frame_id.c_str(), error, bin.x(), bin.y());
  EXPECT_EQ(placed->pose.header.frame_id, "robot4/map");
  EXPECT_LT(error, 0.05);
  EXPECT_FALSE(crate_taken) << "robot4 placed an object at the crate";
  std::filesystem::remove_all(pnh.param<std::string>("library", "/nonexistent"));
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "recognition_test");
  return RUN_ALL_TESTS();
}
