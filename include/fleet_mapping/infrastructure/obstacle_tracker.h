#pragma once
// One track per object over time, and the changes the map should take (the seed's rule): an object that came to
// rest more than distance_threshold from where the map has it, and stayed time_threshold, moves there in the map;
// one that appears and stays is added; one unseen for time_threshold is taken out. Estimates join tracks of their
// class within match_distance one to one, nearest pairs first (two boxes side by side stay two tracks).
// Seconds, metres, map frame.
#include <string>
#include <vector>

#include "fleet_mapping/infrastructure/box_keypoints.h"

namespace fleet_mapping {
namespace infrastructure {

struct TrackerSettings {
  double distance_threshold = 0.5;  // m: a smaller move is not a move
  double time_threshold = 60.0;     // s: how long it must stay (and how long unseen before it goes)
  double settle_tolerance = 0.2;    // m: estimates this near the last count as the object staying
  double match_distance = 3.0;      // m: farther from every track of its class: a new object
  void validate() const;            // throws SettingsError naming the field
};

struct ObstacleChange {
  int id = 0;
  bool had_old = false, has_new = false;  // added: new only; moved: both; gone: old only
  UprightBox old_box, new_box;
};

class ObstacleTracker {
 public:
  explicit ObstacleTracker(const TrackerSettings& s = {});
  // This moment's estimates (class, box); returns what the map should change.
  std::vector<ObstacleChange> update(const std::vector<std::pair<std::string, UprightBox>>& estimates, double now);
  size_t tracks() const { return tracks_.size(); }

 private:
  struct Track {
    int id;
    std::string label;
    bool committed = false;  // the map has it at `placed`
    UprightBox placed, candidate, rest;  // rest: where it was when it last came to rest (at `since`)
    double since = 0.0, last_seen = 0.0;
  };
  double distance(const Track& t, const Eigen::Vector3d& at) const;
  std::vector<int> match(const std::vector<std::pair<std::string, UprightBox>>& estimates) const;

  TrackerSettings s_;
  std::vector<Track> tracks_;
  int next_id_ = 1;
};

}  // namespace infrastructure
}  // namespace fleet_mapping
