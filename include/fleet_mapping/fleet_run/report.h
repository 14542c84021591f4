#pragma once
// The demo's report: one HTML file with the pictures beside it (merged map with each robot's path in its own
// colour, each robot's map, coverage over time), the placement timeline, the objects found and the pass/fail
// summary. ROS-free.
#include <map>
#include <string>
#include <vector>

#include "fleet_mapping/fleet_run/run_figures.h"

namespace fleet_mapping {
namespace fleet_run {

struct ReportInputs {
  const RunInputs* run = nullptr;
  const RunFigures* figures = nullptr;
  std::vector<Check> checks;
  std::vector<std::string> notes;  // lines said at the top (what ran, what was left out)
};

// Writes dir/report.html, dir/report_merged.png, dir/report_<robot>.png and dir/report_coverage.png; throws
// std::runtime_error when a file cannot be written.
void writeReport(const ReportInputs& in, const std::string& dir);

}  // namespace fleet_run
}  // namespace fleet_mapping
