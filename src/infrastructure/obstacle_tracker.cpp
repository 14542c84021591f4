#include "fleet_mapping/infrastructure/obstacle_tracker.h"

#include <algorithm>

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

ObstacleTracker::Track* ObstacleTracker::nearest(const std::string& label, const Eigen::Vector3d& at) {
  Track* best = nullptr;
  double best_d = s_.match_distance;
  for (Track& t : tracks_) {
    if (t.label != label) continue;
    const double d = std::min(planar(t.candidate.centre, at), t.committed ? planar(t.placed.centre, at) : 1e300);
    if (d <= best_d) best_d = d, best = &t;
  }
  return best;
}

std::vector<ObstacleChange> ObstacleTracker::update(const std::vector<std::pair<std::string, UprightBox>>& estimates,
                                                    double now) {
  for (const auto& [label, box] : estimates) {
    Track* t = nearest(label, box.centre);
    if (!t) {
      tracks_.push_back(Track{next_id_++, label, false, {}, box, box, now, now});
      continue;
    }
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
