#pragma once
// How well two grids agree under a transform, by their walls: of the moved grid's walls that land on the fixed
// grid's known cells, how many land near its walls (hits) and how many in its open space (conflicts: farther than
// a margin from its walls, and within an evidence range of them when one is given). And a local refinement that
// moves the transform to bring the moved walls nearest the fixed ones (sub-cell, sub-degree).
#include <opencv2/core.hpp>

namespace fleet_mapping {
namespace merging {

struct Agreement {
  int walls = 0;      // moved walls (seen, see AgreementRule)
  int overlap = 0;    // of them, on fixed known cells
  int hits = 0;       // of them, within the margin of a fixed wall
  int conflicts = 0;  // of them, in fixed open space (see above)
  double across = 0.0;  // how well the hits pin the transform down: the smaller eigenvalue of the scatter of their
                        // unit wall normals, in cells: wall across the weakest direction (0: one straight wall,
                        // that slides along itself; a room's corner: the shorter of its two walls)
  double hitShare() const { return overlap > 0 ? static_cast<double>(hits) / overlap : 0.0; }
  double conflictShare() const { return overlap > 0 ? static_cast<double>(conflicts) / overlap : 0.0; }
  double overlapShare() const { return walls > 0 ? static_cast<double>(overlap) / walls : 0.0; }
};

struct AgreementRule {
  int occupied_threshold = 50;
  int margin_cells = 3;    // a wall this near a wall agrees
  int evidence_cells = 0;  // > 0: open space counts only this near the fixed grid's walls
  int surface_cells = 0;   // > 0: walls are only cells this near a known free cell (a filled-in solid is no wall)
  bool measure_across = false;  // Agreement::across too (blurs and gradients of the whole image: not cheap)
};

// cells: images of one resolution (0..100, kUnknownCell); q_fixed = T q_moved in pixels.
Agreement agreementOf(const cv::Mat& fixed, const cv::Mat& moved, const cv::Matx23d& moved_to_fixed, const AgreementRule& r);

// Moves T (rotation about the moved walls' centre, translation) by descending the mean distance, capped at
// 5 cells, from the moved walls on fixed known cells to the fixed walls: steps of 1 cell / 1 deg halved to 1/8.
cv::Matx23d refineAlignment(const cv::Mat& fixed, const cv::Mat& moved, const cv::Matx23d& moved_to_fixed,
                            int occupied_threshold);

}  // namespace merging
}  // namespace fleet_mapping
