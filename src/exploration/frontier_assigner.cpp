#include "fleet_mapping/exploration/frontier_assigner.h"

#include <algorithm>
#include <cmath>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace exploration {

void AssignerSettings::validate() const {
  require(lambda >= 0.0, "assigner lambda", "must be >= 0");
  require(hysteresis >= 1.0, "assigner hysteresis", "must be >= 1");
  require(goal_match > 0.0, "assigner goal_match", "must be > 0 m");
  require(sensor_range > 0.0, "assigner sensor_range", "must be > 0 m");
  require(shared_discount >= 0.0 && shared_discount <= 1.0, "assigner shared_discount", "must be in [0, 1]");
  require(blacklist_radius >= 0.0 && blacklist_time >= 0.0, "assigner blacklist_radius/time", "must be >= 0");
}

FrontierAssigner::FrontierAssigner(const AssignerSettings& s) : s_(s) { s_.validate(); }

void FrontierAssigner::blacklist(const Eigen::Vector2d& goal, double now) { banned_.push_back({goal, now + s_.blacklist_time}); }

bool FrontierAssigner::blacklisted(const Eigen::Vector2d& p, double now) const {
  return std::any_of(banned_.begin(), banned_.end(),
                     [&](const Banned& b) { return b.until > now && (b.at - p).norm() <= s_.blacklist_radius; });
}

std::vector<Assignment> FrontierAssigner::assign(const std::vector<Frontier>& frontiers,
                                                 const std::vector<RobotPlan>& robots, double now) {
  banned_.erase(std::remove_if(banned_.begin(), banned_.end(), [&](const Banned& b) { return b.until <= now; }),
                banned_.end());
  std::vector<Frontier> open;
  for (const Frontier& f : frontiers)
    if (!blacklisted(f.point, now)) open.push_back(f);
  std::vector<Assignment> out(robots.size());
  std::vector<bool> served(robots.size(), false);
  for (size_t round = 0; round < robots.size(); ++round) {
    // The best (robot, frontier) pair among robots not served yet.
    int best_r = -1, best_f = -1;
    double best = -1e300, best_d = 0.0;
    for (size_t r = 0; r < robots.size(); ++r)
      for (size_t f = 0; !served[r] && f < open.size(); ++f) {
        const double d = robots[r].travel ? robots[r].travel->to(open[f].point) : TravelDistance::kUnreachable;
        if (std::isfinite(d) && score(open[f], d) > best) best = score(open[f], d), best_d = d, best_r = r, best_f = f;
      }
    if (best_r < 0) break;  // nothing reachable for anyone left
    served[best_r] = true;
    Assignment& a = out[best_r];
    a = {true, false, open[best_f], best, best_d};
    const RobotPlan& robot = robots[best_r];
    if (robot.has_goal)  // hysteresis: its current goal, if still a frontier, unless this one is clearly better
      for (const Frontier& f : open) {
        const double d = robot.travel->to(f.point);
        if ((f.point - robot.goal).norm() <= s_.goal_match && std::isfinite(d) &&
            score(f, d) * (score(f, d) > 0 ? s_.hysteresis : 1.0 / s_.hysteresis) >= best) {
          a = {true, true, f, score(f, d), d};
          break;
        }
      }
    open.erase(std::remove_if(open.begin(), open.end(),  // one robot per frontier
                              [&](const Frontier& f) { return (f.point - a.frontier.point).norm() < 1e-9; }),
               open.end());
    for (Frontier& f : open) {  // others near this goal see less that is new
      const double d = (f.point - a.frontier.point).norm();
      if (d < s_.sensor_range) f.gain *= 1.0 - s_.shared_discount * (1.0 - d / s_.sensor_range);
    }
  }
  return out;
}

}  // namespace exploration
}  // namespace fleet_mapping
