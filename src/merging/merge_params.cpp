#include "fleet_mapping/merging/merge_params.h"

#include <cmath>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace merging {

void MergeNodeSettings::validate() const {
  require(map_topic_pattern.find("<robot>") != std::string::npos, "map_topic_pattern", "must contain <robot>");
  require(!world_frame.empty(), "world_frame", "must not be empty");
  require(discovery_rate > 0.0 && estimation_rate > 0.0 && merging_rate > 0.0 && tf_rate > 0.0,
          "discovery_rate/estimation_rate/merging_rate/tf_rate", "must be > 0 Hz");
}

MergeSettings readMergeSettings(const ParamSource& p) {
  MergeSettings s;
  p.read("resolution", s.resolution);
  p.read("crop_padding", s.crop_padding);
  p.read("estimation_resolution", s.estimation_resolution);
  p.read("orb_features", s.orb_features);
  p.read("orb_levels", s.orb_levels);
  p.read("match_ratio", s.match_ratio);
  p.read("ransac_threshold", s.ransac_threshold);
  p.read("ransac_iterations", s.ransac_iterations);
  p.read("max_scale_error", s.max_scale_error);
  p.read("confidence_threshold", s.confidence_threshold);
  p.read("weak_confidence", s.weak_confidence);
  p.read("weak_max_conflict", s.weak_max_conflict);
  p.read("min_inliers", s.min_inliers);
  p.read("max_conflict", s.max_conflict);
  p.read("conflict_margin", s.conflict_margin);
  p.read("evidence_range", s.evidence_range);
  p.read("max_scale_estimate", s.max_scale_estimate);
  p.read("search", s.search);
  p.read("search_cell", s.search_cell);
  p.read("search_hypotheses", s.search_hypotheses);
  p.read("min_hit_share", s.min_hit_share);
  p.read("changed_min_hit_share", s.changed_min_hit_share);
  p.read("min_distinctness", s.min_distinctness);
  p.read("changed_building", s.changed_building);
  p.read("changed_overlap_factor", s.changed_overlap_factor);
  p.read("strict_first_placement", s.strict_first_placement);
  p.read("first_placement_overlap", s.first_placement_overlap);
  p.read("first_placement_strict_overlap", s.first_placement_strict_overlap);
  p.read("strict_overlap_factor", s.strict_overlap_factor);
  p.read("first_placement_evidence_range", s.first_placement_evidence_range);
  p.read("confirm_first_placement", s.confirm_first_placement);
  p.read("confirm_growth", s.confirm_growth);
  p.read("confirm_finds", s.confirm_finds);
  p.read("confirm_still_share", s.confirm_still_share);
  p.read("confirm_tolerance", s.confirm_tolerance);
  p.read("confirm_tolerance_angle", s.confirm_tolerance_angle);
  p.read("surface_cells", s.surface_cells);
  p.read("min_overlap_share", s.min_overlap_share);
  p.read("min_wall_across", s.min_wall_across);
  p.read("min_overlap_walls", s.min_overlap_walls);
  p.read("keep_placements", s.keep_placements);
  p.read("kept_tolerance", s.kept_tolerance);
  p.read("kept_tolerance_angle", s.kept_tolerance_angle);
  p.read("occupied_threshold", s.occupied_threshold);
  p.read("composition", s.composition);
  s.validate();
  return s;
}

MergeNodeSettings readMergeNodeSettings(const ParamSource& p) {
  MergeNodeSettings s;
  p.read("map_topic_pattern", s.map_topic_pattern);
  p.read("world_frame", s.world_frame);
  p.read("reference_robot", s.reference_robot);
  p.read("known_init_poses", s.known_init_poses);
  p.read("discovery_rate", s.discovery_rate);
  p.read("estimation_rate", s.estimation_rate);
  p.read("merging_rate", s.merging_rate);
  p.read("tf_rate", s.tf_rate);
  s.validate();
  return s;
}

std::optional<Pose2D> readInitialPose(const ParamSource& p, const std::string& robot) {
  std::vector<double> v;
  if (!p.get("initial_poses/" + robot, v)) return std::nullopt;
  require(v.size() == 3 && std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]),
          "initial_poses/" + robot, "must be [x m, y m, yaw rad], finite");
  return Pose2D{v[0], v[1], v[2]};
}

}  // namespace merging
}  // namespace fleet_mapping
