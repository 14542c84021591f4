#pragma once
// ROS face of the depth odometry, for robots without wheel encoders: the depth cloud and the track commands
// (<motor_topic>/{left,right}/speed) in; <ns>/odom (nav_msgs/Odometry with covariance) and odom -> base_link at
// the camera rate out, with the state (tracking, degenerate, coasting, lost) on /diagnostics. The camera's place
// on the base and the track width come from robot_description.
#include <diagnostic_updater/diagnostic_updater.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Float32.h>
#include <tf2_ros/transform_broadcaster.h>

#include <map>
#include <memory>
#include <string>

#include "fleet_mapping/mapping/depth_odometry.h"
#include "fleet_mapping/ros/stage_timings.h"

namespace fleet_mapping {

class DepthOdometryNode {
 public:
  DepthOdometryNode(ros::NodeHandle nh, ros::NodeHandle pnh);  // throws SettingsError on bad params

 private:
  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& msg);
  void onTrack(bool left, float speed);
  void publish(const mapping::OdometryEstimate& e, const ros::Time& stamp);
  void report(diagnostic_updater::DiagnosticStatusWrapper& s);

  ros::NodeHandle nh_, pnh_;
  StageTimings timings_{pnh_};  // ~stage_timings
  std::unique_ptr<mapping::DepthOdometry> odometry_;
  std::unique_ptr<mapping::CommandedMotion> commands_;
  double left_ = 0.0, right_ = 0.0;
  std::string odom_frame_, base_frame_, camera_frame_;
  ros::Subscriber cloud_sub_, left_sub_, right_sub_;
  ros::Publisher odom_pub_;
  tf2_ros::TransformBroadcaster tf_;
  diagnostic_updater::Updater diagnostics_;
  mapping::OdometryEstimate last_;
  std::map<std::string, size_t> counts_;  // frames per state, and refusals
  double ms_last_ = 0.0;
};

}  // namespace fleet_mapping
