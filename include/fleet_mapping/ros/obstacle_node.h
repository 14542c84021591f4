#pragma once
// ROS face of the infrastructure cameras: each camera's BoxDetectionArray (<camera_namespace>/<name>/detections)
// and CameraInfo, its pose by TF at the detections' stamp, joined and triangulated at ~rate_hz and tracked; the
// map's obstacles published whole (latched) on `obstacles` whenever one is added, moved or gone, and drawn on
// `obstacle_markers`. Cameras from ~cameras, or (empty list) every <camera_namespace>/*/detections topic.
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>

#include <map>
#include <string>
#include <vector>

#include "fleet_mapping/BoxDetectionArray.h"
#include "fleet_mapping/ObstacleArray.h"
#include "fleet_mapping/infrastructure/obstacle_locator.h"
#include "fleet_mapping/infrastructure/obstacle_tracker.h"
#include "fleet_mapping/ros/tf_policy.h"

namespace fleet_mapping {

class ObstacleNode {
 public:
  ObstacleNode(ros::NodeHandle nh, ros::NodeHandle pnh);  // throws SettingsError on bad settings

 private:
  struct Camera {
    std::string name;
    ros::Subscriber detections_sub, info_sub;
    BoxDetectionArray::ConstPtr detections;
    sensor_msgs::CameraInfo::ConstPtr info;
  };
  void addCamera(const std::string& name);
  void discoverCameras();
  void cycle();
  bool frameOf(const Camera& c, infrastructure::CameraFrame& frame);
  void apply(const std::vector<infrastructure::ObstacleChange>& changes,
             const std::vector<infrastructure::LocatedBox>& located, const ros::Time& now);
  void publishMarkers(const std::vector<infrastructure::LocatedBox>& located, const ros::Time& now);

  ros::NodeHandle nh_, pnh_;
  std::string camera_ns_ = "/cameras", map_frame_ = "map";
  double max_age_ = 1.0;
  infrastructure::LocatorSettings locator_;
  std::unique_ptr<infrastructure::ObstacleTracker> tracker_;
  std::map<std::string, Camera> cameras_;
  std::map<uint32_t, Obstacle> obstacles_;  // what the map has
  ros_conv::NodeTf tf_;  // detections at their stamp
  ros::Publisher obstacles_pub_, markers_pub_;
  ros::Timer timer_, discover_timer_;
};

}  // namespace fleet_mapping
