#pragma once
// A run's stage timings: the period summaries each node publishes on ~stage_timings, summed up per node and
// stage for the report. ROS-free.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "fleet_mapping/common/stage_stats.h"

namespace fleet_mapping {
namespace fleet_run {

struct StageTiming {
  size_t count = 0;        // samples over the run
  double median_ms = 0.0;  // the periods' medians' median, each period weighted by its samples
  double max_ms = 0.0;
};

using StageKey = std::pair<std::string, std::string>;  // node ("/robot1/mapper"), stage ("insert")

class StageRecorder {
 public:
  void add(const std::string& node, const std::string& stage, const StageSummary& period);
  std::map<StageKey, StageTiming> timings() const;

 private:
  struct Track {
    std::vector<std::pair<double, size_t>> medians;  // per period: median, samples
    double max_ms = 0.0;
    size_t count = 0;
  };
  std::map<StageKey, Track> tracks_;
};

}  // namespace fleet_run
}  // namespace fleet_mapping
