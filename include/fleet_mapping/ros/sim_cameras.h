#pragma once
// The simulator's fixed infrastructure cameras on ROS: per camera /cameras/<name>/detections (BoxDetectionArray)
// and /cameras/<name>/camera_info at a rate, a static TF world -> <name>_optical_frame; and the move_object service.
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <string>
#include <vector>

#include "fleet_mapping/MoveObject.h"
#include "fleet_mapping/sim/box_detector.h"
#include "fleet_mapping/sim/simulation.h"

namespace fleet_mapping {

class SimCameras {
 public:
  // Parameters under pnh: camera_rate_hz, and the detector's (pixel_noise_px, dropout_probability, ...).
  SimCameras(ros::NodeHandle nh, ros::NodeHandle pnh, sim::Simulation& sim, const std::string& world_frame,
             tf2_ros::StaticTransformBroadcaster& static_tf);
  void publishIfDue(const ros::Time& stamp);  // once per simulator step

 private:
  bool onMove(MoveObject::Request& req, MoveObject::Response& res);

  sim::Simulation& sim_;
  std::string world_frame_;
  std::unique_ptr<sim::BoxDetector> detector_;
  std::vector<ros::Publisher> detections_, infos_;
  ros::ServiceServer move_;
  double period_ = 0.2, next_ = 0.0;
};

}  // namespace fleet_mapping
