#include "fleet_mapping/ros/stage_timings.h"

#include <diagnostic_msgs/DiagnosticArray.h>

namespace fleet_mapping {

namespace {

diagnostic_msgs::KeyValue keyValue(const std::string& key, double value) {
  diagnostic_msgs::KeyValue kv;
  kv.key = key, kv.value = std::to_string(value);
  return kv;
}

}  // namespace

StageTimings::StageTimings(ros::NodeHandle& pnh, double period) {
  pub_ = pnh.advertise<diagnostic_msgs::DiagnosticArray>("stage_timings", 1, true);
  timer_ = pnh.createWallTimer(ros::WallDuration(period), [this](const ros::WallTimerEvent&) { publish(); });
}

void StageTimings::add(const std::string& stage, double ms) {
  std::lock_guard<std::mutex> lock(mutex_);
  stats_.add(stage, ms);
}

void StageTimings::publish() {
  std::map<std::string, StageSummary> period;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    period = stats_.take();
  }
  if (period.empty()) return;  // nothing timed: the last summary stays latched
  diagnostic_msgs::DiagnosticArray a;
  a.header.stamp = ros::Time::now();
  for (const auto& [stage, s] : period) {
    diagnostic_msgs::DiagnosticStatus st;
    st.level = diagnostic_msgs::DiagnosticStatus::OK;
    st.name = stage, st.hardware_id = ros::this_node::getName(), st.message = "stage timings";
    st.values = {keyValue("median_ms", s.median_ms), keyValue("max_ms", s.max_ms), keyValue("count", static_cast<double>(s.count))};
    a.status.push_back(st);
  }
  pub_.publish(a);
}

}  // namespace fleet_mapping
