// The infrastructure cameras' obstacles as a costmap layer (fleet_mapping::CameraObstacleLayer): subscribes
// <obstacles_topic> (default /obstacles, fleet_mapping/ObstacleArray, the whole state) and writes each obstacle's
// footprint lethal; a moved one updates its previous and its new footprint only. Parameters under ~<name>/.
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>

#include <set>

#include "fleet_mapping/ObstacleArray.h"
#include "fleet_mapping/costmap/camera_obstacle_layer.h"
#include "fleet_mapping/ros/box_detection_conversions.h"
#include "fleet_mapping/ros/layer_callbacks.h"
#include "fleet_mapping/ros/params.h"

namespace fleet_mapping {
namespace plugins {

class CameraObstacleLayer : public costmap::CameraObstacleLayer {
 protected:
  void onInitialize() override {
    const ros_conv::RosParamSource p(ros::NodeHandle("~/" + name()));
    queue_ = ros_conv::layerCallbackQueue();
    p.read("obstacles_topic", topic_);
    bool enabled = true;
    p.read("enabled", enabled);
    if (enabled) subscribe();
    else deactivate();
  }
  void onActivate() override { subscribe(); }
  void onDeactivate() override { sub_.shutdown(); }

 private:
  void subscribe() {
    ros::NodeHandle ns;
    if (queue_) ns.setCallbackQueue(queue_);
    sub_ = ns.subscribe(topic_, 5, &CameraObstacleLayer::onObstacles, this);
  }
  void onObstacles(const ObstacleArray::ConstPtr& msg) {
    std::set<std::string> present;
    for (const Obstacle& o : msg->obstacles) {
      const costmap::Polygon f = ros_conv::fromPolygonMsg(o.footprint);
      if (f.size() < 3 || !std::all_of(f.begin(), f.end(), [](const Eigen::Vector2d& v) { return v.allFinite(); })) {
        ROS_WARN_THROTTLE(5.0, "costmap %s: obstacle %u has no usable footprint; ignored", name().c_str(), o.id);
        continue;
      }
      present.insert(std::to_string(o.id));
      setObstacle(std::to_string(o.id), f);
    }
    for (const std::string& id : known_)
      if (!present.count(id)) removeObstacle(id);
    known_ = present;
  }

  ros::CallbackQueue* queue_ = nullptr;
  std::string topic_ = "/obstacles";
  std::set<std::string> known_;
  ros::Subscriber sub_;
};

}  // namespace plugins
}  // namespace fleet_mapping

PLUGINLIB_EXPORT_CLASS(fleet_mapping::plugins::CameraObstacleLayer, fleet_mapping::costmap::Layer)
