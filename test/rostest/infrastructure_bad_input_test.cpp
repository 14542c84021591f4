// Bad input for obstacle_node and static_map_update_node; see infrastructure_bad_input.test.
#include <gtest/gtest.h>
#include <rosgraph_msgs/Log.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <cmath>

#include "fleet_mapping/BoxDetectionArray.h"
#include "fleet_mapping/ObstacleArray.h"
#include "fleet_mapping/common/map_file.h"
#include "fleet_mapping/infrastructure/camera_model.h"
#include "fleet_mapping/infrastructure/obstacle_locator.h"
#include "fleet_mapping/ros/box_detection_conversions.h"
#include "fleet_mapping/ros/conversions.h"
#include "rostest_helpers.h"

namespace fm = fleet_mapping;
namespace fi = fleet_mapping::infrastructure;

namespace {

struct FakeCamera {
  std::string name;
  fi::CameraModel model;
  ros::Publisher detections, info;
};

fi::UprightBox boxAt(double x, double y, double sx, double sy, double sz) {
  fi::UprightBox b;
  b.centre = {x, y, 0.5 * sz}, b.size = {sx, sy, sz}, b.yaw = 0.2;
  return b;
}

fm::BoxDetection seen(const fi::CameraModel& m, const fi::UprightBox& box) {
  fm::ros_conv::BoxPixels px;
  const fi::BoxPoints p = fi::boxKeypoints(box);
  for (int k = 0; k < fi::kKeypoints; ++k) m.project(p[k], px[k]);
  return fm::ros_conv::toBoxDetectionMsg("box", 0.9, px, 640, 480);
}

}  // namespace

TEST(InfrastructureBadInput, NodesKeepRunningWarnByNameAndEraseNoWall) {
  ros::NodeHandle nh;
  std::vector<std::string> log;
  ros::Subscriber rosout = nh.subscribe<rosgraph_msgs::Log>("/rosout", 100, [&](const auto& m) { log.push_back(m->msg); });
  fm::ObstacleArray::ConstPtr obstacles;
  ros::Subscriber obs = nh.subscribe<fm::ObstacleArray>("/obstacles", 5, [&](const auto& m) { obstacles = m; });
  fm_rostest::MapListener map(nh, "/map");

  tf2_ros::StaticTransformBroadcaster static_tf;
  std::vector<FakeCamera> cams(4);
  const char* names[] = {"good_a", "good_b", "no_info", "no_tf"};
  const Eigen::Vector3d at[] = {{0.15, 0.15, 2.4}, {6.85, 0.15, 2.4}, {6.85, 7.85, 2.4}, {0.15, 7.85, 2.4}};
  std::vector<geometry_msgs::TransformStamped> frames;
  for (int i = 0; i < 4; ++i) {
    cams[i].name = names[i];
    cams[i].model.k = fi::CameraModel::intrinsics(640, 480, M_PI / 3.0);
    cams[i].model.world_T_optical = fi::CameraModel::lookAt(at[i], {3.5, 3.5, 0.0});
    cams[i].detections = nh.advertise<fm::BoxDetectionArray>("/cameras/" + cams[i].name + "/detections", 2);
    cams[i].info = nh.advertise<sensor_msgs::CameraInfo>("/cameras/" + cams[i].name + "/camera_info", 1, true);
    if (cams[i].name != "no_info") cams[i].info.publish(fm::ros_conv::toCameraInfo(cams[i].model.k, cams[i].name, ros::Time::now()));
    if (cams[i].name == "no_tf") continue;
    geometry_msgs::TransformStamped t = tf2::eigenToTransform(cams[i].model.world_T_optical);
    t.header.frame_id = "map", t.child_frame_id = cams[i].name, t.header.stamp = ros::Time::now();
    frames.push_back(t);
  }
  static_tf.sendTransform(frames);

  const fi::UprightBox good = boxAt(3.0, 2.0, 0.5, 0.5, 0.5), lone = boxAt(5.5, 1.2, 0.4, 0.4, 0.4);
  const fi::UprightBox huge = boxAt(3.5, 4.0, 8.0, 6.0, 2.0);
  auto publishAll = [&] {
    for (FakeCamera& c : cams) {
      fm::BoxDetectionArray a;
      a.header = fm::ros_conv::header(c.name, ros::Time::now());
      a.image_width = 640, a.image_height = 480;
      a.detections = {seen(c.model, good), seen(c.model, huge)};
      if (c.name == "good_a") {
        a.detections.push_back(seen(c.model, lone));
        fm::BoxDetection nan_kp = seen(c.model, good), inf_kp = nan_kp, short_kp = nan_kp;
        nan_kp.u[3] = NAN, inf_kp.v[0] = INFINITY, short_kp.u.resize(5), short_kp.v.resize(5);
        a.detections.insert(a.detections.end(), {nan_kp, inf_kp, short_kp});
      }
      c.detections.publish(a);
    }
  };
  auto placedNear = [&](double x, double y) -> const fm::Obstacle* {
    for (const auto& o : obstacles ? obstacles->obstacles : std::vector<fm::Obstacle>())
      if (std::hypot(o.centre.x - x, o.centre.y - y) < 0.15) return &o;
    return nullptr;
  };
  ros::WallTime last;
  auto feeding = [&](const std::function<bool()>& done) {
    return fm_rostest::spinUntil([&] {
      if (ros::WallTime::now() - last > ros::WallDuration(0.2)) publishAll(), last = ros::WallTime::now();
      return done();
    }, 25.0);
  };
  EXPECT_TRUE(feeding([&] { return placedNear(good.centre.x(), good.centre.y()) && placedNear(lone.centre.x(), lone.centre.y()); }))
      << "the good box and the one-camera box were not placed";
  const fm::Obstacle* l = placedNear(lone.centre.x(), lone.centre.y());
  ASSERT_TRUE(l);
  EXPECT_TRUE(l->from_floor) << "one camera: the floor fallback, flagged";
  EXPECT_EQ(l->cameras, 1u);
  for (const auto& o : obstacles->obstacles) EXPECT_LT(std::max(o.size.x, o.size.y), 4.0) << "the huge box was placed";
  auto warned = [&](const std::string& what) {
    return std::any_of(log.begin(), log.end(), [&](const std::string& m) { return m.find(what) != std::string::npos; });
  };
  EXPECT_TRUE(feeding([&] { return warned("camera no_info skipped") && warned("camera no_tf skipped"); }))
      << "no warning naming the camera without CameraInfo or TF";
  EXPECT_TRUE(warned("not finite")) << "no warning for non-finite keypoints";
  EXPECT_TRUE(warned("needs 9 keypoints")) << "no warning for 5 keypoints";
  EXPECT_TRUE(warned("refused")) << "no warning for the huge box";

  // A footprint far larger than the map, straight to the static map: refused, no wall erased.
  const fm::OccupancyGridData walls = fm::loadMapFile(ros::NodeHandle("~").param<std::string>("map_file", ""));
  ros::Publisher direct = nh.advertise<fm::ObstacleArray>("/obstacles", 1);
  fm_rostest::spinUntil([&] { return direct.getNumSubscribers() > 1; }, 5.0);
  fm::ObstacleArray bad = *obstacles;
  fm::Obstacle giant;
  giant.id = 999, giant.label = "box";
  giant.footprint = fm::ros_conv::toPolygonMsg(fi::footprintOf(boxAt(6.0, 4.0, 60.0, 50.0, 2.0)));
  giant.has_previous = true, giant.previous_footprint = giant.footprint;
  bad.obstacles.push_back(giant);
  const size_t wholes = map.wholes;
  direct.publish(bad);
  EXPECT_TRUE(feeding([&] { return warned("obstacle 999 (box) refused"); })) << "no warning for the giant footprint";
  EXPECT_EQ(map.wholes, wholes) << "the map changed for a refused obstacle";
  size_t lost = 0;
  for (size_t i = 0; i < walls.data.size() && i < map.map.data.size(); ++i) lost += walls.data[i] >= 50 && map.map.data[i] < 50;
  EXPECT_EQ(lost, 0u) << "wall cells erased";
  EXPECT_TRUE(ros::service::exists("/obstacles/get_loggers", false)) << "obstacle_node died";
  EXPECT_TRUE(ros::service::exists("/static_map/get_loggers", false)) << "static_map_update_node died";
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "infrastructure_bad_input_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
