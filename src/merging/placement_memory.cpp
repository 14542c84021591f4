// Accepted once, a placement stays unless new evidence contradicts it: the pipeline remembers where it placed each
// grid (by id) and refuses a later pair that would move two such grids while the walls still agree with both.
#include <cmath>

#include "fleet_mapping/merging/merging_pipeline.h"

namespace fleet_mapping {
namespace merging {

namespace {

GridResult keptAt(const Pose2D& global_T_grid) {
  GridResult r;
  r.merged = true, r.global_T_grid = global_T_grid;
  return r;
}

std::string metresAndDegrees(const Pose2D& d) {
  char text[64];
  std::snprintf(text, sizeof text, "%.2f m, %.1f deg", std::hypot(d.x, d.y), std::abs(d.yaw) * 180.0 / M_PI);
  return text;
}

}  // namespace

std::vector<bool> MergingPipeline::keptPlacementsHold() const {
  // Kept, fed now and not contradicted by any other kept grid it overlaps, at the kept places, with today's walls.
  std::vector<bool> holds(prepared_.size(), false);
  if (!s_.keep_placements) return holds;
  for (size_t g = 0; g < prepared_.size(); ++g)
    holds[g] = !prepared_[g].data.empty() && kept_placements_.count(ids_[g]) > 0;
  std::vector<bool> agreed = holds;
  for (size_t g = 0; g < holds.size(); ++g)
    for (size_t k = 0; k < holds.size() && agreed[g]; ++k)
      if (k != g && holds[k])
        agreed[g] = !contradicted(agreementBetween(k, keptAt(kept_placements_.at(ids_[k])), g,
                                                   keptAt(kept_placements_.at(ids_[g]))));
  return agreed;
}

void MergingPipeline::refuseAgainstKept() {
  const std::vector<bool> holds = keptPlacementsHold();
  for (PairRecord& p : pairs_) {
    if (!p.estimate.ok || !holds[p.i] || !holds[p.j] || p.j_scale != 1.0) continue;
    const Pose2D kept = compose(inverse(kept_placements_.at(ids_[p.i])), kept_placements_.at(ids_[p.j]));
    const Pose2D off = compose(inverse(kept), p.i_T_j);
    if (withinOffset(off, s_.kept_tolerance, s_.kept_tolerance_angle)) continue;
    p.estimate.ok = false;
    p.estimate.reason = "it would move both grids " + metresAndDegrees(off) +
                        " from where they were kept, and the walls there agree (confidence " +
                        std::to_string(p.estimate.confidence).substr(0, 4) + ")";
  }
}

void MergingPipeline::rememberPlacements() {
  kept_placements_.clear();
  for (size_t k = 0; k < results_.size(); ++k)
    if (results_[k].merged && results_[k].scale == 1.0 && !ids_[k].empty()) kept_placements_[ids_[k]] = results_[k].global_T_grid;
}

}  // namespace merging
}  // namespace fleet_mapping
