#pragma once
// Timing helpers shared by the benchmark programs.
#include <algorithm>
#include <vector>

#include "fleet_mapping/common/stopwatch.h"

namespace fm_bench {

using Clock = fleet_mapping::SteadyClock;
using fleet_mapping::msSince;

inline double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// The fastest of repeated timings (this VM's neighbours slow single runs down, never speed them up).
inline double fastest(const std::vector<double>& t) { return *std::min_element(t.begin(), t.end()); }

// The q-quantile (0..1, nearest rank) of v; 0 for none.
inline double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

}  // namespace fm_bench
