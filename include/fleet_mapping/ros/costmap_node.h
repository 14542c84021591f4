#pragma once
// ROS face of the layered costmap: layers loaded by name through pluginlib from ~plugins (costmap_2d's
// [{name, type}] list), the footprint from ~footprint / ~robot_radius or the URDF, updated at
// ~update_frequency; publishes <ns>/costmap (nav_msgs/OccupancyGrid, costmap_2d's translation; whole on a new
// size and to each new subscriber) and <ns>/costmap_updates (map_msgs/OccupancyGridUpdate of the changed box).
#include <pluginlib/class_loader.hpp>
#include <ros/ros.h>

#include <memory>
#include <string>

#include "fleet_mapping/costmap/footprint.h"
#include "fleet_mapping/costmap/layered_costmap.h"
#include "fleet_mapping/ros/tf_policy.h"
#include "fleet_mapping/ros/stage_timings.h"

namespace fleet_mapping {

class CostmapNode {
 public:
  CostmapNode(ros::NodeHandle nh, ros::NodeHandle pnh);  // throws SettingsError on bad plugins or footprint

 private:
  void loadPlugins();
  costmap::Polygon readFootprint() const;
  void update();
  void publishFull();

  ros::NodeHandle nh_, pnh_;
  StageTimings timings_{pnh_};  // ~stage_timings
  pluginlib::ClassLoader<costmap::Layer> loader_;  // outlives the layers it made
  std::unique_ptr<costmap::LayeredCostmap> layered_;
  std::string global_frame_, base_frame_;
  GridGeometry published_;
  bool ever_published_ = false;
  ros_conv::NodeTf tf_;  // the robot's latest pose
  ros::Publisher costmap_pub_, update_pub_;
  ros::Timer timer_;
};

}  // namespace fleet_mapping
