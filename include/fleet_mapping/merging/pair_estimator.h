#pragma once
// One pair of grids: ORB features matched by Hamming distance with a ratio test, a similarity transform by
// RANSAC (OpenCV's estimateAffinePartial2D) whose scale must be 1 within max_scale_error, a rigid refit on
// its inliers, m-explore's confidence, and a check that the walls of each grid land on walls (or unknown)
// of the other (wall_agreement.h). Transforms are in pixels: q_i = R q_j + t for pixel q_j of grid j.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "fleet_mapping/merging/merge_settings.h"

namespace fleet_mapping {
namespace merging {

struct GridFeatures {
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  cv::Mat cells;  // the cell image the features came from (0..100, kUnknownCell)
};

GridFeatures detectFeatures(const cv::Mat& cells, const MergeSettings& s);

struct PairEstimate {
  bool ok = false;
  int matches = 0, inliers = 0;
  double confidence = 0.0;
  double scale = 0.0;     // of the similarity fit, before the rigid refit
  bool scaled = false;    // j_to_i keeps that scale (max_scale_estimate): j's cells are scale times i's
  double conflict = 0.0;  // the larger share of walls landing in open space, both ways
  int overlap_walls = 0;
  cv::Matx23d j_to_i = cv::Matx23d::eye();  // pixels of j -> pixels of i (rigid)
  std::string reason;                       // why it was refused, or "ok"
};

// margin_cells, evidence_cells: MergeSettings::conflict_margin and evidence_range at the grids' resolution.
PairEstimate estimatePair(const GridFeatures& i, const GridFeatures& j, const MergeSettings& s, int margin_cells,
                          int evidence_cells = 0);

// A pair ORB could not place: the correlative search's hypotheses (correlative_search.h), each refined
// (wall_agreement.h) and scored both ways on walls a sensor saw (surface_cells); placed when one agrees (at least
// min_hit_share of each grid's overlapping walls on the other's, at most weak_max_conflict in its open space, 4x
// min_overlap_walls of overlap, both ways) and no other hypothesis that agrees lies elsewhere (ambiguous: refused);
// or, failing that, when one agrees by the changed-building rule (changed_min_hit_share, max_conflict) and stands
// out: its net agreement min_distinctness times that of every other place with over half its overlap.
PairEstimate searchPair(const cv::Mat& cells_i, const cv::Mat& cells_j, double metres_per_cell, const MergeSettings& s,
                        int margin_cells, int evidence_cells);

// Closed-form least-squares rotation + translation taking src onto dst (at least 2 points).
cv::Matx23d fitRigid(const std::vector<cv::Point2f>& src, const std::vector<cv::Point2f>& dst);

}  // namespace merging
}  // namespace fleet_mapping
