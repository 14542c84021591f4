#pragma once
// A node's stage timings on ~stage_timings (diagnostic_msgs/DiagnosticArray, latched): every period of wall time
// one status per stage timed in it, its name the stage, hardware_id the node, values median_ms, max_ms, count.
// fleet_monitor_node finds every */stage_timings topic and records them with the nodes' CPU and memory.
#include <ros/ros.h>

#include <mutex>
#include <string>

#include "fleet_mapping/common/stage_stats.h"
#include "fleet_mapping/common/stopwatch.h"

namespace fleet_mapping {

class StageTimings {
 public:
  explicit StageTimings(ros::NodeHandle& pnh, double period = 5.0);
  void add(const std::string& stage, double ms);  // any thread
  void since(const std::string& stage, SteadyClock::time_point t0) { add(stage, msSince(t0)); }

 private:
  void publish();

  ros::Publisher pub_;
  ros::WallTimer timer_;
  std::mutex mutex_;
  StageStats stats_;
};

}  // namespace fleet_mapping
