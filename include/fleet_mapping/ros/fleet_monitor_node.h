#pragma once
// Watches a simulated fleet run for the demo: records coverage, the robots' true paths, states, placements in the
// merged map, objects, collisions and what each robot sends and receives (fleet_run::RunLog), prints a progress
// line every few seconds, and ends the run when exploration says "explored" or at the time limit: it saves the
// merged map and each robot's map, writes the log under ~results_dir and shuts down (required in the launch file,
// so roslaunch stops the rest).
#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <std_msgs/UInt32.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <topic_tools/shape_shifter.h>
#include <visualization_msgs/MarkerArray.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "fleet_mapping/ExplorationStatus.h"
#include "fleet_mapping/fleet_run/run_log.h"

namespace fleet_mapping {

class FleetMonitorNode {
 public:
  FleetMonitorNode(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  struct Watched {  // one robot
    geometry_msgs::PoseStamped truth;
    bool have_truth = false, placed = false;
    double confidence = 0.0;
    double sent = 0.0, received = 0.0;  // bytes since the warm-up ended
  };

  void subscribeRobot(const std::string& robot);
  void countBytes(const std::string& robot, bool sent, const std::string& topic);
  void onTf(const tf2_msgs::TFMessage::ConstPtr& msg);
  void onMergeStatus(const std_msgs::String::ConstPtr& msg);
  void onExploration(const ExplorationStatus::ConstPtr& msg);
  void watchStageTimings();  // subscribes every */stage_timings topic not watched yet
  void onStageTimings(const diagnostic_msgs::DiagnosticArray::ConstPtr& msg);
  void sample();
  void samplePlacement(const std::string& robot, Watched& w, double t);
  void recordPlacement(const std::string& robot, fleet_run::RobotRecord& r);
  void finish(const std::string& reason);
  void saveMaps();
  double elapsed() const;

  ros::NodeHandle nh_, pnh_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_{tf_buffer_};
  std::vector<ros::Subscriber> subs_;
  ros::Timer sample_timer_;
  ros::WallTimer progress_timer_, load_timer_;
  fleet_run::NodeLoadRecorder loads_;
  fleet_run::StageRecorder stages_;
  std::set<std::string> timing_topics_;
  std::map<std::string, Watched> watched_;
  fleet_run::RunLog log_;
  std::string results_dir_, map_frame_ = "map";
  double reachable_free_m2_ = 0.0;   // the world's free area the robots can reach (coverage's denominator)
  double time_limit_ = 900.0, warm_up_ = 30.0;  // s of sim time
  ros::Time start_;
  ros::WallTime wall_start_;
  bool finished_ = false;
};

}  // namespace fleet_mapping
