#include "fleet_mapping/recognition/belief_filter.h"

#include <algorithm>
#include <set>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace recognition {

void BeliefSettings::validate() const {
  require(rise > 0.0 && rise <= 1.0, "belief_rise", "must be in (0, 1]");
  require(decay >= 0.0 && decay < 1.0, "belief_decay", "must be in [0, 1)");
  require(same_place > 0.0, "same_place", "must be > 0 m");
  require(position_gain > 0.0 && position_gain <= 1.0, "position_gain", "must be in (0, 1]");
  require(forget_below >= 0.0 && forget_below < 1.0, "forget_below", "must be in [0, 1)");
}

std::string Place::best() const {
  auto it = std::max_element(belief.begin(), belief.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  return it == belief.end() ? "" : it->first;
}

double Place::weight() const {
  double w = 0.0;
  for (const auto& [name, b] : belief) w = std::max(w, b);
  return w;
}

BeliefFilter::BeliefFilter(const BeliefSettings& s) : s_(s) { s_.validate(); }

Place* BeliefFilter::nearest(const Eigen::Vector3d& p) {
  Place* best = nullptr;
  for (Place& pl : places_)
    if ((pl.position - p).norm() <= s_.same_place && (!best || (pl.position - p).norm() < (best->position - p).norm())) best = &pl;
  return best;
}

void BeliefFilter::update(const std::vector<Observation>& detections) {
  std::set<std::pair<int, std::string>> seen;  // (place, object) detected this frame
  for (const Observation& o : detections) {
    Place* pl = nearest(o.position);
    if (!pl) places_.push_back({next_id_++, o.position, {}}), pl = &places_.back();
    double& b = pl->belief[o.object];
    b += s_.rise * std::clamp(o.confidence, 0.0, 1.0) * (1.0 - b);
    if (pl->best() == o.object) pl->position += s_.position_gain * (o.position - pl->position);
    seen.insert({pl->id, o.object});
  }
  for (Place& pl : places_)
    for (auto& [name, b] : pl.belief)
      if (!seen.count({pl.id, name})) b *= 1.0 - s_.decay;
  places_.erase(std::remove_if(places_.begin(), places_.end(), [&](const Place& p) { return p.weight() < s_.forget_below; }),
                places_.end());
}

}  // namespace recognition
}  // namespace fleet_mapping
