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

}  // namespace fm_bench
