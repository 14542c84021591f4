#pragma once
// ROS face of the depth-only recogniser: clouds in (camera/depth/points, one per min_period, subscribed
// only for that frame), recognition paused while the tracks move (robot/motor/{left,right}/speed); the
// record UX as services (list_clusters, select_next, select_previous, record, delete_object, reload) and a
// click (rviz Publish Point on /clicked_point selects the cluster nearest it; a selection follows its cluster
// from frame to frame); out: objects_in (fleet_mapping/MapObject, map frame, for the
// mapper), recognised_objects (MarkerArray: the selected cluster yellow, places green with high belief and
// red with low) and recogniser/timings (diagnostic_msgs, per stage).
#include <ros/ros.h>
#include <geometry_msgs/PointStamped.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Float32.h>
#include <std_srvs/Trigger.h>

#include <memory>
#include <string>

#include "fleet_mapping/ObjectName.h"
#include "fleet_mapping/recognition/belief_filter.h"
#include "fleet_mapping/recognition/recogniser.h"
#include "fleet_mapping/ros/stage_timings.h"
#include "fleet_mapping/ros/tf_policy.h"

namespace fleet_mapping {

class RecogniserNode {
 public:
  RecogniserNode(ros::NodeHandle nh, ros::NodeHandle pnh);  // throws SettingsError on bad params

 private:
  void askForFrame();  // subscribes for one cloud unless the robot moves
  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& msg);
  bool moving() const;
  void place(const recognition::FrameResult& frame, const std::string& camera_frame, const ros::Time& stamp);
  void publishMarkers(const std::string& camera_frame, const ros::Time& stamp);
  void publishTimings(const recognition::FrameResult& frame, const std::string& state);
  void onClicked(const geometry_msgs::PointStamped::ConstPtr& msg);  // rviz's Publish Point selects a cluster
  int nearestDetection(const Eigen::Vector3f& p, float within) const;  // index in last_, or -1
  bool onList(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool onSelect(int step, std_srvs::Trigger::Response& res);
  bool onRecord(ObjectName::Request& req, ObjectName::Response& res);
  bool onDelete(ObjectName::Request& req, ObjectName::Response& res);
  bool onReload(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);  // another robot recorded

  ros::NodeHandle nh_, pnh_;
  StageTimings stage_timings_{pnh_};  // ~stage_timings (~timings: every frame's)
  recognition::SegmentationSettings seg_;
  recognition::DescriptorSettings desc_;
  std::unique_ptr<recognition::SignatureLibrary> library_;
  std::unique_ptr<recognition::BeliefFilter> beliefs_;
  std::string map_frame_, library_dir_;
  double motion_threshold_ = 0.02, motion_timeout_ = 0.5, min_period_ = 0.5, high_belief_ = 0.5;
  float left_ = 0.0f, right_ = 0.0f;
  ros::Time last_motor_;
  ros::Timer frame_timer_;
  recognition::FrameResult last_;  // the clusters in view, for the record UX
  std::string last_camera_frame_;  // the frame they are in
  int selected_ = 0;
  Eigen::Vector3f selected_at_ = Eigen::Vector3f::Constant(1e9f);  // its centroid: followed into new frames
  static constexpr float kKeepSelection = 0.3f, kClickReach = 0.5f;  // m
  ros_conv::NodeTf tf_;  // clouds at their stamp, clicked points
  ros::Subscriber cloud_sub_, left_sub_, right_sub_, click_sub_;
  ros::Publisher objects_pub_, markers_pub_, timings_pub_;
  std::vector<ros::ServiceServer> services_;
};

}  // namespace fleet_mapping
