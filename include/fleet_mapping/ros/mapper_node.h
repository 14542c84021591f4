#pragma once
// ROS face of the band mapper: clouds + TF odometry in; map (whole: on a new size, to each new reader, every
// full_map_period), map_updates (the changed tiles), map_metadata, map -> odom and the band scan out; save
// and load services. Frames carry the robot's TF prefix (its namespace).
#include <nav_msgs/GetMap.h>
#include <nav_msgs/LoadMap.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>
#include <mutex>
#include <string>

#include "fleet_mapping/MapObject.h"
#include "fleet_mapping/SaveMap.h"
#include "fleet_mapping/common/map_changes.h"
#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/mapping/loop_closure.h"
#include "fleet_mapping/mapping/map_canvas.h"
#include "fleet_mapping/mapping/mapper.h"
#include "fleet_mapping/mapping/voxel_point_map.h"
#include "fleet_mapping/ros/tf_policy.h"
#include "fleet_mapping/ros/stage_timings.h"

namespace fleet_mapping {

class MapperNode {
 public:
  MapperNode(ros::NodeHandle nh, ros::NodeHandle pnh);  // throws SettingsError on bad params

 private:
  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& msg);
  bool lookupSensor(const sensor_msgs::PointCloud2& msg, Eigen::Isometry3d& odom_T_sensor);
  void publishMap(bool force);
  void sendWholeTo(const ros::SingleSubscriberPublisher& p);
  void publishTf();
  void publishBandScan(const ros::Time& stamp);
  void publishObjectsAndPoints();
  void onObject(const MapObject::ConstPtr& msg);
  bool onSave(SaveMap::Request& req, SaveMap::Response& res);
  bool onLoad(nav_msgs::LoadMap::Request& req, nav_msgs::LoadMap::Response& res);
  bool onGetMap(nav_msgs::GetMap::Request& req, nav_msgs::GetMap::Response& res);
  double robotHeight(double fallback) const;
  void readAutosave(const ParamSource& params);
  bool oneCloudSource();
  void reportClouds(diagnostic_updater::DiagnosticStatusWrapper& stat);
  void resumeFrom(const std::string& base);
  void autosave();

  ros::NodeHandle nh_, pnh_;
  StageTimings timings_{pnh_};  // ~stage_timings
  std::unique_ptr<mapping::Mapper> own_mapper_;        // without loop closure
  std::unique_ptr<mapping::LoopClosingMapper> loops_;  // with it (its live mapper is the map)
  mapping::Mapper* mapper_ = nullptr;
  std::unique_ptr<mapping::VoxelPointMap> point_map_;  // when ~publish_point_map
  std::mutex mutex_;  // the mapper, between the cloud callback, timers and services
  std::string map_frame_, odom_frame_;
  double transform_tolerance_ = 0.1;
  bool publish_band_scan_ = true, dirty_ = true, publish_updates_ = true;
  std::string autosave_path_;  // "": no autosave
  bool unsaved_ = false;       // changed since the last autosave
  double cloud_timeout_ = 2.0;  // s (wall) without a cloud: a frozen camera on /diagnostics
  ros::WallTime last_cloud_;
  long clouds_refused_ = 0;
  long clouds_malformed_ = 0, clouds_not_inserted_ = 0;  // refused by the reader / by the mapper (no valid points)
  double full_map_period_ = 120.0;  // s: the whole map at least this often (readers that missed an update)
  mapping::MapCanvas canvas_{4 * mapping::TiledGrid::kTileSize};  // the cells published
  MapChanges changes_;             // since the last publish, in ~update_tile tiles
  // s (wall): the published grid takes a new size at most this often, unless the camera came within half a margin
  // of its edge
  double min_resize_period_ = 30.0;
  Eigen::Vector2i sensor_cell_{0, 0};  // the camera at the last cloud, map cells
  bool have_sensor_ = false;
  ros::Time last_whole_;
  ros::WallTime last_resize_;
  ros::Time last_tf_stamp_;
  ros_conv::NodeTf tf_;  // clouds at their stamp, objects
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  ros::Subscriber cloud_sub_, object_sub_;
  ros::Publisher map_pub_, update_pub_, meta_pub_, scan_pub_, objects_pub_, points_pub_;
  ros::ServiceServer save_srv_, load_srv_, get_srv_;
  ros::WallTimer map_timer_, autosave_timer_;
  ros::Timer tf_timer_;
};

}  // namespace fleet_mapping
