#pragma once
// How well two grids agree under a transform, by their walls: of the moved grid's walls that land on the fixed
// grid's known cells, how many land near its walls (hits) and how many in its open space (conflicts: farther than
// a margin from its walls, and within an evidence range of them when one is given). And a local refinement that
// moves the transform to bring the moved walls nearest the fixed ones (sub-cell, sub-degree).
#include <algorithm>
#include <opencv2/core.hpp>
#include <vector>

namespace fleet_mapping {
namespace merging {

struct Agreement {
  int walls = 0;      // moved walls (seen, see AgreementRule)
  int overlap = 0;    // of them, on fixed known cells
  int judged = 0;     // of those, where the fixed grid has evidence (within the evidence range of its walls)
  int hits = 0;       // of them, within the margin of a fixed wall
  int conflicts = 0;  // of them, in fixed open space (see above)
  double across = 0.0;  // how well the hits pin the transform down: the smaller eigenvalue of the scatter of their
                        // unit wall normals, in cells: wall across the weakest direction (0: one straight wall,
                        // that slides along itself; a room's corner: the shorter of its two walls)
  double hitShare() const { return judged > 0 ? static_cast<double>(hits) / judged : 0.0; }
  double conflictShare() const { return judged > 0 ? static_cast<double>(conflicts) / judged : 0.0; }
  double overlapShare() const { return walls > 0 ? static_cast<double>(overlap) / walls : 0.0; }
};

struct AgreementRule {
  int occupied_threshold = 50;
  int margin_cells = 3;    // a wall this near a wall agrees
  int evidence_cells = 0;  // > 0: open space counts only this near the fixed grid's walls
  int surface_cells = 0;   // > 0: walls are only cells this near a known free cell (a filled-in solid is no wall)
  bool measure_across = false;  // Agreement::across too (blurs and gradients of the whole image: not cheap)
};

// A fixed grid as agreement sees it: its cells, its walls (as the rule takes them) and the distance to them, made
// once for judging many transforms.
struct WallView {
  cv::Mat cells, walls, dist;
};
WallView wallView(const cv::Mat& cells, const AgreementRule& r);

// cells: images of one resolution (0..100, kUnknownCell); q_fixed = T q_moved in pixels.
Agreement agreementOf(const WallView& fixed, const cv::Mat& moved, const cv::Matx23d& moved_to_fixed, const AgreementRule& r);
inline Agreement agreementOf(const cv::Mat& fixed, const cv::Mat& moved, const cv::Matx23d& moved_to_fixed,
                             const AgreementRule& r) {
  return agreementOf(wallView(fixed, r), moved, moved_to_fixed, r);
}

// Both ways under one transform: j's walls on i (under j_to_i) and i's walls on j (under its inverse).
struct MutualAgreement {
  Agreement on_i, on_j;
  int overlap() const { return std::min(on_i.overlap, on_j.overlap); }
  double hitShare() const { return std::min(on_i.hitShare(), on_j.hitShare()); }
  double conflictShare() const { return std::max(on_i.conflictShare(), on_j.conflictShare()); }
};
MutualAgreement mutualAgreement(const WallView& i, const WallView& j, const cv::Matx23d& j_to_i, const AgreementRule& r);
inline MutualAgreement mutualAgreement(const cv::Mat& cells_i, const cv::Mat& cells_j, const cv::Matx23d& j_to_i,
                                       const AgreementRule& r) {
  return mutualAgreement(wallView(cells_i, r), wallView(cells_j, r), j_to_i, r);
}

// T applied to a point.
inline cv::Point2d applied(const cv::Matx23d& T, const cv::Point2d& p) {
  return {T(0, 0) * p.x + T(0, 1) * p.y + T(0, 2), T(1, 0) * p.x + T(1, 1) * p.y + T(1, 2)};
}

// Moves T (rotation about the moved walls' centre, translation) by descending the mean distance, capped at
// 5 cells, from the moved walls on fixed known cells to the fixed walls: steps of 1 cell / 1 deg halved down to
// finest_step (1/8; a measure of a map's rotation goes finer).
// Made once per pair of grids (the fixed walls' distance field, the moved walls), then refine() per transform.
class AlignmentRefiner {
 public:
  AlignmentRefiner(const cv::Mat& fixed, const cv::Mat& moved, int occupied_threshold);
  cv::Matx23d refine(const cv::Matx23d& moved_to_fixed, double finest_step = 0.125) const;

 private:
  cv::Mat dist_, known_;
  std::vector<cv::Point2d> moved_walls_;  // pixels of moved, thinned to a few thousand
};
inline cv::Matx23d refineAlignment(const cv::Mat& fixed, const cv::Mat& moved, const cv::Matx23d& moved_to_fixed,
                                   int occupied_threshold, double finest_step = 0.125) {
  return AlignmentRefiner(fixed, moved, occupied_threshold).refine(moved_to_fixed, finest_step);
}

}  // namespace merging
}  // namespace fleet_mapping
