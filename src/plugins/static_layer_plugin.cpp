// costmap_2d's static layer as a plugin (fleet_mapping::StaticLayer): subscribes <map_topic> (default "map", in
// the costmap node's namespace) and, with subscribe_to_updates, <map_topic>_updates; parameters under ~<name>/.
#include <map_msgs/OccupancyGridUpdate.h>
#include <nav_msgs/OccupancyGrid.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>

#include "fleet_mapping/costmap/costmap_params.h"
#include "fleet_mapping/ros/conversions.h"
#include "fleet_mapping/ros/layer_callbacks.h"
#include "fleet_mapping/ros/params.h"

namespace fleet_mapping {
namespace plugins {

class StaticLayer : public costmap::StaticLayer {
 protected:
  void onInitialize() override {
    nh_ = ros::NodeHandle("~/" + name());
    queue_ = ros_conv::layerCallbackQueue();  // the host's, kept for every later subscription
    const ros_conv::RosParamSource p(nh_);
    setSettings(costmap::readStaticLayerSettings(p));
    p.read("map_topic", topic_);
    p.read("subscribe_to_updates", updates_);
    bool enabled = true;
    p.read("enabled", enabled);
    if (enabled) subscribe();
    else deactivate();
  }
  void onActivate() override { subscribe(); }
  void onDeactivate() override { map_sub_.shutdown(), update_sub_.shutdown(); }

 private:
  void subscribe() {
    ros::NodeHandle ns;
    if (queue_) ns.setCallbackQueue(queue_);
    map_sub_ = ns.subscribe(topic_, 1, &StaticLayer::onMap, this);
    if (updates_) update_sub_ = ns.subscribe(topic_ + "_updates", 50, &StaticLayer::onUpdate, this);
  }
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
    OccupancyGridData map;
    std::string why;
    if (ros_conv::fromOccupancyGridMsg(*msg, map, why)) return setMap(map);
    ROS_WARN_THROTTLE(5.0, "costmap %s: ignoring a bad map on %s: %s", name().c_str(), map_sub_.getTopic().c_str(),
                      why.c_str());
  }
  void onUpdate(const map_msgs::OccupancyGridUpdate::ConstPtr& msg) {
    std::string why;
    if (!applyUpdate(ros_conv::fromOccupancyGridUpdateMsg(*msg), why))
      ROS_WARN_THROTTLE(5.0, "costmap %s: refused an update on %s: %s", name().c_str(),
                        update_sub_.getTopic().c_str(), why.c_str());
  }

  ros::NodeHandle nh_;
  ros::CallbackQueue* queue_ = nullptr;
  std::string topic_ = "map";
  bool updates_ = true;
  ros::Subscriber map_sub_, update_sub_;
};

}  // namespace plugins
}  // namespace fleet_mapping

PLUGINLIB_EXPORT_CLASS(fleet_mapping::plugins::StaticLayer, fleet_mapping::costmap::Layer)
