#include "fleet_mapping/fleet_run/stage_log.h"

#include <algorithm>
#include <cmath>

namespace fleet_mapping {
namespace fleet_run {

void StageRecorder::add(const std::string& node, const std::string& stage, const StageSummary& period) {
  if (period.count == 0 || !std::isfinite(period.median_ms) || !std::isfinite(period.max_ms)) return;
  Track& t = tracks_[{node, stage}];
  t.medians.emplace_back(period.median_ms, period.count);
  t.max_ms = std::max(t.max_ms, period.max_ms), t.count += period.count;
}

std::map<StageKey, StageTiming> StageRecorder::timings() const {
  std::map<StageKey, StageTiming> out;
  for (auto [key, t] : tracks_) {
    std::sort(t.medians.begin(), t.medians.end());
    size_t seen = 0;  // the weighted median: the first period median with half the samples at or below it
    double median = t.medians.back().first;
    for (const auto& [m, n] : t.medians)
      if ((seen += n) * 2 >= t.count) {
        median = m;
        break;
      }
    out[key] = {t.count, median, t.max_ms};
  }
  return out;
}

}  // namespace fleet_run
}  // namespace fleet_mapping
