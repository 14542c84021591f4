#pragma once
// ROS face of the map merger: finds robots at run time (every OccupancyGrid topic matching the pattern),
// estimates where each robot's map frame lies (or takes known initial poses), and publishes the merged
// /map, TF world_frame -> <robot>/map for each merged robot, and a status line per robot. The last good
// transform of a robot is kept when a new estimate fails; a robot whose topic goes away is dropped. Estimation runs
// on its own thread with one pipeline kept across rounds (each robot's prepared map and features, its pairs'
// estimates: only maps that changed are estimated again), so callbacks and the TF timer never wait for it.
#include <map_msgs/OccupancyGridUpdate.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <regex>
#include <string>
#include <thread>

#include "fleet_mapping/SaveMap.h"
#include "fleet_mapping/merging/merge_params.h"
#include "fleet_mapping/merging/merging_pipeline.h"
#include "fleet_mapping/ros/stage_timings.h"

namespace fleet_mapping {

class MergeNode {
 public:
  MergeNode(ros::NodeHandle nh, ros::NodeHandle pnh);  // throws SettingsError on bad params
  ~MergeNode();

 private:
  struct Robot {
    std::string topic, map_frame;
    ros::Subscriber sub, update_sub;  // its map and the map's updates (<topic>_updates)
    OccupancyGridData grid;
    bool have_grid = false;
    std::optional<Pose2D> world_T_map;  // the last good placement
    double confidence = 0.0;
    std::string status = "waiting for its first map";
  };

  void discover();
  void onMap(const std::string& robot, const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onMapUpdate(const std::string& robot, const map_msgs::OccupancyGridUpdate::ConstPtr& msg);
  void estimationLoop();  // the worker thread
  void estimate();
  void compose();
  void publishTf();
  void publishStatusLocked();  // with mutex_ held
  // ~save_map: <path>.{pgm,yaml} (map_server) and <path>_overlay.png, each robot's walls in its own colour.
  bool onSave(SaveMap::Request& req, SaveMap::Response& res);
  std::vector<std::string> usableRobots() const;  // with a grid, in name order

  ros::NodeHandle nh_, pnh_;
  StageTimings timings_{pnh_};  // ~stage_timings
  merging::MergeSettings settings_;
  merging::MergeNodeSettings node_;
  std::regex pattern_;
  std::map<std::string, Robot> robots_;
  std::string reference_;
  ros::Publisher map_pub_, status_pub_;
  ros::ServiceServer save_srv_;
  OccupancyGridData merged_;
  cv::Mat overlay_;
  tf2_ros::TransformBroadcaster tf_;
  ros::Time last_tf_stamp_;  // one TF per clock tick: a repeated stamp makes every listener warn (TF_REPEATED_DATA)
  ros::Timer discover_timer_, merge_timer_, tf_timer_;
  std::mutex mutex_;  // robots_, reference_, merged_, overlay_ between the spinner and the estimation thread
  std::unique_ptr<merging::MergingPipeline> estimator_;  // the estimation thread's only
  std::atomic<bool> stop_{false};
  std::thread worker_;
};

}  // namespace fleet_mapping
