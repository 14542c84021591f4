#pragma once
// Milliseconds since a steady-clock instant: the stage timings of the cores and the benchmarks.
#include <chrono>

namespace fleet_mapping {

using SteadyClock = std::chrono::steady_clock;

inline double msSince(SteadyClock::time_point t0) {
  return std::chrono::duration<double, std::milli>(SteadyClock::now() - t0).count();
}

}  // namespace fleet_mapping
