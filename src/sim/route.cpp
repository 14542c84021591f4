#include "fleet_mapping/sim/route.h"

#include <cmath>
#include <string>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace sim {

Route::Route(std::vector<RouteSegment> segments) : segments_(std::move(segments)) {
  for (size_t i = 0; i < segments_.size(); ++i) {
    const RouteSegment& s = segments_[i];
    const std::string f = "route[" + std::to_string(i) + "]";
    require(std::isfinite(s.left) && std::isfinite(s.right), f, "track speeds must be finite");
    require(s.duration > 0.0 && std::isfinite(s.duration), f, "duration must be > 0 s");
  }
}

Route Route::fromFlat(const std::vector<double>& flat) {
  require(flat.size() % 3 == 0, "route", "expected [left, right, duration] triples, got " +
                                             std::to_string(flat.size()) + " numbers");
  std::vector<RouteSegment> segs;
  for (size_t i = 0; i + 2 < flat.size(); i += 3) segs.push_back({flat[i], flat[i + 1], flat[i + 2]});
  return Route(segs);
}

bool Route::commandAt(double t, double& left, double& right) const {
  left = right = 0.0;
  if (t < 0.0) return true;
  for (const RouteSegment& s : segments_) {
    if (t < s.duration) {
      left = s.left;
      right = s.right;
      return true;
    }
    t -= s.duration;
  }
  return false;
}

double Route::duration() const {
  double d = 0.0;
  for (const RouteSegment& s : segments_) d += s.duration;
  return d;
}

}  // namespace sim
}  // namespace fleet_mapping
