// searchPair: the correlative search's hypotheses for a pair ORB could not place, refined and judged by their walls.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "fleet_mapping/merging/correlative_search.h"
#include "fleet_mapping/merging/pair_estimator.h"
#include "fleet_mapping/merging/wall_agreement.h"

namespace fleet_mapping {
namespace merging {
namespace {

struct Judged {
  cv::Matx23d j_to_i;
  MutualAgreement a;
};

// Overlap enough to judge a placement by: 4x min_overlap_walls both ways, min_overlap_share of one grid's walls.
bool judgeable(const MutualAgreement& a, const MergeSettings& s) {
  return a.overlap() >= 4 * s.min_overlap_walls && std::max(a.on_i.overlapShare(), a.on_j.overlapShare()) >= s.min_overlap_share;
}

// Both ways: hits and conflicts as the strict rule (or the changed-building rule) asks, overlap enough (times
// strict_overlap_factor, or changed_overlap_factor for the changed-building rule).
bool agreesBarAcross(const MutualAgreement& a, const MergeSettings& s, bool changed) {
  return a.hitShare() >= (changed ? s.changed_min_hit_share : s.min_hit_share) &&
         a.conflictShare() <= (changed ? s.max_conflict : s.weak_max_conflict) && judgeable(a, s) &&
         a.overlap() >= (changed ? s.changed_overlap_factor : s.strict_overlap_factor) * 4 * s.min_overlap_walls;
}

bool agrees(const Judged& h, const MergeSettings& s, double metres_per_cell, bool changed = false) {
  return agreesBarAcross(h.a, s, changed) && std::min(h.a.on_i.across, h.a.on_j.across) * metres_per_cell >= s.min_wall_across;
}

// How well a placement agrees, the weaker way: the share of walls on walls less the share in open space.
double netAgreement(const MutualAgreement& a) {
  return std::min(a.on_i.hitShare() - a.on_i.conflictShare(), a.on_j.hitShare() - a.on_j.conflictShare());
}

// Two placements of one grid more than 2 deg or two conflict margins (at the grid's centre) apart: another place,
// not the same one refined to a slightly different optimum.
bool elsewhere(const cv::Matx23d& a, const cv::Matx23d& b, const cv::Point2d& centre, int margin_cells) {
  const double dyaw = std::remainder(std::atan2(a(1, 0), a(0, 0)) - std::atan2(b(1, 0), b(0, 0)), 2.0 * M_PI);
  return std::abs(dyaw) > 2.0 * M_PI / 180.0 || cv::norm(applied(a, centre) - applied(b, centre)) > 2.0 * margin_cells;
}

std::string summary(const char* what, const MutualAgreement& a, double m) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s (hits %.2f / %.2f, open space %.2f / %.2f, overlap %d / %d walls, %.0f / %.0f %%, "
                "%.1f / %.1f m across)", what, a.on_i.hitShare(), a.on_j.hitShare(), a.on_i.conflictShare(), a.on_j.conflictShare(),
                a.on_i.overlap, a.on_j.overlap, 100.0 * a.on_i.overlapShare(), 100.0 * a.on_j.overlapShare(), a.on_i.across * m,
                a.on_j.across * m);
  return buf;
}

// Each hypothesis refined and judged; the walls across measured where the rest passes (either rule).
std::vector<Judged> judgedHypotheses(const cv::Mat& cells_i, const cv::Mat& cells_j, double metres_per_cell,
                                     const MergeSettings& s, const AgreementRule& rule) {
  SearchSettings ss;
  ss.cell = s.search_cell, ss.hypotheses = s.search_hypotheses, ss.occupied_threshold = s.occupied_threshold;
  std::vector<Judged> judged;
  const WallView view_i = wallView(cells_i, rule), view_j = wallView(cells_j, rule);
  const AlignmentRefiner refiner(cells_i, cells_j, s.occupied_threshold);
  for (const SearchHypothesis& h : correlativeSearch(cells_i, cells_j, metres_per_cell, ss)) {
    Judged j;
    j.j_to_i = refiner.refine(h.j_to_i);
    j.a = mutualAgreement(view_i, view_j, j.j_to_i, rule);
    if (agreesBarAcross(j.a, s, true) || agreesBarAcross(j.a, s, false)) {
      AgreementRule measured = rule;
      measured.measure_across = true;
      j.a = mutualAgreement(view_i, view_j, j.j_to_i, measured);
    }
    judged.push_back(j);
  }
  return judged;
}

// The agreeing placement (by the strict or the changed-building rule) with the largest overlap; nullptr: none.
const Judged* largestAgreeing(const std::vector<Judged>& judged, const MergeSettings& s, double metres_per_cell, bool changed) {
  const Judged* best = nullptr;
  for (const Judged& h : judged)
    if (agrees(h, s, metres_per_cell, changed) && (!best || h.a.overlap() > best->a.overlap())) best = &h;
  return best;
}

// Maps of a changed building or another sensor: agreement alone is not enough, the placement must also stand out
// (as Lowe's ratio test for a keypoint): every other place with over half its overlap agrees (net) at most
// 1 / min_distinctness as well. The largest such placement agreeing by the changed-building rule; nullptr: none.
const Judged* distinctPlacement(const std::vector<Judged>& judged, const MergeSettings& s, double metres_per_cell,
                                const cv::Point2d& centre, int margin_cells) {
  const Judged* best = largestAgreeing(judged, s, metres_per_cell, true);
  if (!best) return nullptr;
  for (const Judged& h : judged)
    if (2 * h.a.overlap() > best->a.overlap() && elsewhere(best->j_to_i, h.j_to_i, centre, margin_cells) &&
        netAgreement(best->a) < s.min_distinctness * netAgreement(h.a))
      return nullptr;
  return best;
}

}  // namespace

PairEstimate searchPair(const cv::Mat& cells_i, const cv::Mat& cells_j, double metres_per_cell, const MergeSettings& s,
                        int margin_cells, int evidence_cells) {
  const AgreementRule rule{s.occupied_threshold, margin_cells, evidence_cells, s.surface_cells};
  const std::vector<Judged> judged = judgedHypotheses(cells_i, cells_j, metres_per_cell, s, rule);
  PairEstimate e;
  e.scale = 1.0;
  if (judged.empty()) return e.reason = "search: no walls to search with", e;
  // The strict rule's largest placement; another place agreeing over half as much makes it ambiguous.
  const Judged* best = largestAgreeing(judged, s, metres_per_cell, false);
  const cv::Point2d centre(0.5 * cells_j.cols, 0.5 * cells_j.rows);
  for (const Judged& h : judged)
    if (best && &h != best && agrees(h, s, metres_per_cell) && 2 * h.a.overlap() > best->a.overlap() &&
        elsewhere(best->j_to_i, h.j_to_i, centre, margin_cells))
      return e.j_to_i = best->j_to_i, e.reason = summary("search: two places agree, ambiguous", best->a, metres_per_cell), e;
  const Judged* changed = best || !s.changed_building ? nullptr : distinctPlacement(judged, s, metres_per_cell, centre, margin_cells);
  const Judged& top = best ? *best : changed ? *changed : judged.front();
  e.j_to_i = top.j_to_i;
  e.overlap_walls = top.a.overlap();
  e.conflict = top.a.conflictShare();
  e.confidence = top.a.hitShare();  // the spanning tree's weight
  if (!best && !changed) return e.reason = summary("search: no placement agrees", top.a, metres_per_cell), e;
  e.ok = true;
  e.reason = summary(best ? "ok, by the correlative search" : "ok, by the correlative search, standing out from every other place",
                     top.a, metres_per_cell);
  return e;
}

}  // namespace merging
}  // namespace fleet_mapping
