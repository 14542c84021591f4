#include "fleet_mapping/merging/merge_settings.h"

#include <cmath>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace merging {

void MergeSettings::validate() const {
  require(resolution >= 0.0 && std::isfinite(resolution), "resolution", "must be >= 0 m (0: the first grid's)");
  require(estimation_resolution >= 0.0, "estimation_resolution", "must be >= 0 m");
  require(crop_padding >= 0, "crop_padding", "must be >= 0 cells");
  require(orb_features >= 10, "orb_features", "must be >= 10");
  require(orb_levels >= 1 && orb_levels <= 16, "orb_levels", "must be in 1..16");
  require(match_ratio > 0.0 && match_ratio <= 1.0, "match_ratio", "must be in (0, 1]");
  require(ransac_threshold > 0.0, "ransac_threshold", "must be > 0 cells");
  require(ransac_iterations >= 10, "ransac_iterations", "must be >= 10");
  require(max_scale_error > 0.0 && max_scale_error < 0.5, "max_scale_error", "must be in (0, 0.5)");
  require(confidence_threshold >= 0.0, "confidence_threshold", "must be >= 0");
  require(weak_confidence >= 0.0 && weak_confidence <= confidence_threshold, "weak_confidence",
          "must be in [0, confidence_threshold]");
  require(weak_max_conflict >= 0.0 && weak_max_conflict <= 1.0, "weak_max_conflict", "must be in [0, 1]");
  require(min_inliers >= 3, "min_inliers", "must be >= 3");
  require(max_conflict > 0.0 && max_conflict <= 1.0, "max_conflict", "must be in (0, 1]");
  require(std::isfinite(max_scale_estimate) && max_scale_estimate >= 0.0 && max_scale_estimate < 0.5, "max_scale_estimate",
          "must be in [0, 0.5)");
  require(std::isfinite(search_cell) && search_cell > 0.0, "search_cell", "must be > 0 m");
  require(search_hypotheses >= 1 && search_hypotheses <= 50, "search_hypotheses", "must be in [1, 50]");
  require(min_hit_share > 0.0 && min_hit_share <= 1.0, "min_hit_share", "must be in (0, 1]");
  require(changed_min_hit_share > 0.0 && changed_min_hit_share <= 1.0, "changed_min_hit_share", "must be in (0, 1]");
  require(std::isfinite(min_distinctness) && min_distinctness >= 1.0, "min_distinctness", "must be >= 1");
  require(surface_cells >= 0, "surface_cells", "must be >= 0");
  require(min_overlap_share >= 0.0 && min_overlap_share <= 1.0, "min_overlap_share", "must be in [0, 1]");
  require(std::isfinite(min_wall_across) && min_wall_across >= 0.0, "min_wall_across", "must be >= 0 m");
  require(conflict_margin >= 0.0, "conflict_margin", "must be >= 0 m");
  require(std::isfinite(evidence_range), "evidence_range", "must be finite (<= 0: anywhere)");
  require(min_overlap_walls >= 0, "min_overlap_walls", "must be >= 0 cells");
  require(std::isfinite(changed_overlap_factor) && changed_overlap_factor >= 1.0, "changed_overlap_factor", "must be >= 1");
  require(std::isfinite(strict_overlap_factor) && strict_overlap_factor >= 1.0, "strict_overlap_factor", "must be >= 1");
  require(std::isfinite(first_placement_strict_overlap) && first_placement_strict_overlap >= 1.0,
          "first_placement_strict_overlap", "must be >= 1");
  require(std::isfinite(first_placement_overlap) && (first_placement_overlap == 0.0 || first_placement_overlap >= 1.0),
          "first_placement_overlap", "must be 0 (off) or >= 1");
  require(std::isfinite(confirm_growth) && confirm_growth >= 0.0, "confirm_growth", "must be >= 0");
  require(std::isfinite(first_placement_evidence_range), "first_placement_evidence_range", "must be finite (<= 0: anywhere)");
  require(confirm_finds >= 1, "confirm_finds", "must be >= 1");
  require(std::isfinite(confirm_still_share) && confirm_still_share >= 0.0, "confirm_still_share", "must be >= 0");
  require(std::isfinite(confirm_tolerance) && confirm_tolerance > 0.0, "confirm_tolerance", "must be > 0 m");
  require(std::isfinite(confirm_tolerance_angle) && confirm_tolerance_angle > 0.0 && confirm_tolerance_angle <= M_PI,
          "confirm_tolerance_angle", "must be in (0, pi] rad");
  require(std::isfinite(kept_tolerance) && kept_tolerance > 0.0, "kept_tolerance", "must be > 0 m");
  require(std::isfinite(kept_tolerance_angle) && kept_tolerance_angle > 0.0 && kept_tolerance_angle <= M_PI,
          "kept_tolerance_angle", "must be in (0, pi] rad");
  require(occupied_threshold >= 1 && occupied_threshold <= 100, "occupied_threshold", "must be in 1..100");
  require(composition == "mean" || composition == "median" || composition == "max", "composition",
          "must be mean, median or max, not '" + composition + "'");
}

}  // namespace merging
}  // namespace fleet_mapping
