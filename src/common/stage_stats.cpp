#include "fleet_mapping/common/stage_stats.h"

#include <algorithm>
#include <cmath>

namespace fleet_mapping {

void StageStats::add(const std::string& stage, double ms) {
  if (std::isfinite(ms) && ms >= 0.0) samples_[stage].push_back(ms);
}

std::map<std::string, StageSummary> StageStats::take() {
  std::map<std::string, StageSummary> out;
  for (auto& [stage, v] : samples_) {
    if (v.empty()) continue;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    out[stage] = {v[v.size() / 2], *std::max_element(v.begin(), v.end()), v.size()};
  }
  samples_.clear();
  return out;
}

}  // namespace fleet_mapping
