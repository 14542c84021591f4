#pragma once
// A scripted drive: a list of (left track speed, right track speed, duration) segments, m/s and seconds.
#include <vector>

namespace fleet_mapping {
namespace sim {

struct RouteSegment {
  double left = 0.0;
  double right = 0.0;
  double duration = 0.0;
};

class Route {
 public:
  Route() = default;
  explicit Route(std::vector<RouteSegment> segments);  // throws SettingsError on a bad segment
  // From a flat list [l0, r0, d0, l1, r1, d1, ...] as ROS params give it.
  static Route fromFlat(const std::vector<double>& flat);

  // Track speeds at time t since the start; false once the route is over (speeds then 0).
  bool commandAt(double t, double& left, double& right) const;
  double duration() const;
  const std::vector<RouteSegment>& segments() const { return segments_; }

 private:
  std::vector<RouteSegment> segments_;
};

}  // namespace sim
}  // namespace fleet_mapping
