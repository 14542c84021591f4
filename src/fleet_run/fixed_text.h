#pragma once
// A number with a fixed count of digits after the point, for the report's tables and the summary (private to
// fleet_run).
#include <cstdio>
#include <string>

namespace fleet_mapping {
namespace fleet_run {

inline std::string fixedText(double v, int digits) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

}  // namespace fleet_run
}  // namespace fleet_mapping
