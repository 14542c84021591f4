#include "fleet_mapping/infrastructure/obstacle_tracker.h"

#include <algorithm>
#include <tuple>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace infrastructure {

namespace {
double planar(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).head<2>().norm(); }
}  // namespace

void TrackerSettings::validate() const {
  require(distance_threshold >= 0.0, "distance_threshold", "must be >= 0 m");
  require(time_threshold >= 0.0, "time_threshold", "must be >= 0 s");
  require(settle_tolerance > 0.0, "settle_tolerance", "must be > 0 m");
  require(match_distance > 0.0, "match_distance", "must be > 0 m");
}

ObstacleTracker::ObstacleTracker(const TrackerSettings& s) : s_(s) { s_.validate(); }

double ObstacleTracker::distance(const Track& t, const Eigen::Vector3d& at) const {
  return std::min(planar(t.candidate.centre, at), t.committed ? planar(t.placed.centre, at) : 1e300);
}

// Estimate index -> track index (-1: a new object), one to one, nearest pairs first.
std::vector<int> ObstacleTracker::match(const std::vector<std::pair<std::string, UprightBox>>& estimates) const {
  std::vector<std::tuple<double, int, int>> pairs;
  for (size_t e = 0; e < estimates.size(); ++e)
    for (size_t t = 0; t < tracks_.size(); ++t) {
      if (tracks_[t].label != estimates[e].first) continue;
      const double d = distance(tracks_[t], estimates[e].second.centre);
      if (d <= s_.match_distance) pairs.emplace_back(d, static_cast<int>(e), static_cast<int>(t));
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> of_estimate(estimates.size(), -1);
  std::vector<bool> taken(tracks_.size(), false);
  for (const auto& [d, e, t] : pairs)
    if (of_estimate[e] < 0 && !taken[t]) of_estimate[e] = t, taken[t] = true;
  return of_estimate;
}

std::vector<ObstacleChange> ObstacleTracker::update(const std::vector<std::pair<std::string, UprightBox>>& estimates,
                                                    double now) {
  const std::vector<int> matched = match(estimates);
  for (size_t e = 0; e < estimates.size(); ++e) {
    const UprightBox& box = estimates[e].second;
    if (matched[e] < 0) {
      tracks_.push_back(Track{next_id_++, estimates[e].first, false, {}, box, box, now, now});
      continue;
    }
    Track* t = &tracks_[matched[e]];
    // Farther than settle_tolerance from where it came to rest: on the move, the clock starts again.
    if (planar(t->rest.centre, box.centre) > s_.settle_tolerance) t->since = now, t->rest = box;
    t->candidate = box, t->last_seen = now;
  }
  std::vector<ObstacleChange> changes;
  for (Track& t : tracks_) {
    const bool stayed = now - t.since >= s_.time_threshold && t.last_seen >= t.since;
    const bool moved = !t.committed || planar(t.candidate.centre, t.placed.centre) > s_.distance_threshold;
    if (stayed && moved && now - t.last_seen < s_.time_threshold) {
      changes.push_back({t.id, t.committed, true, t.placed, t.candidate});
      t.committed = true, t.placed = t.candidate;
    }
  }
  // Unseen for time_threshold: out of the map, and forgotten.
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    if (now - it->last_seen < s_.time_threshold) {
      ++it;
      continue;
    }
    if (it->committed) changes.push_back({it->id, true, false, it->placed, {}});
    it = tracks_.erase(it);
  }
  return changes;
}

}  // namespace infrastructure
}  // namespace fleet_mapping
