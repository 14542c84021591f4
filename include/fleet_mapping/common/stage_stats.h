#pragma once
// A node's stage timings over a period, as it publishes them on ~stage_timings: per stage the median, the
// largest and how many, in milliseconds (the thesis's performance logger). ROS-free.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace fleet_mapping {

struct StageSummary {
  double median_ms = 0.0, max_ms = 0.0;
  size_t count = 0;
};

class StageStats {
 public:
  void add(const std::string& stage, double ms);  // a NaN or negative time is not a time: ignored
  // The summaries of the period since the last call (stages without a sample left out); starts a new period.
  std::map<std::string, StageSummary> take();

 private:
  std::map<std::string, std::vector<double>> samples_;
};

}  // namespace fleet_mapping
