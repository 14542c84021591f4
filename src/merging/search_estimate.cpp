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
  Agreement ij, ji;  // j's walls on i, i's walls on j
};

// All but the walls across (measured only for a placement that passes the rest).
bool agreesBarAcross(const Judged& h, const MergeSettings& s) {
  return std::min(h.ij.hitShare(), h.ji.hitShare()) >= s.min_hit_share &&
         std::max(h.ij.conflictShare(), h.ji.conflictShare()) <= s.weak_max_conflict &&
         std::min(h.ij.overlap, h.ji.overlap) >= 4 * s.min_overlap_walls &&
         std::max(h.ij.overlapShare(), h.ji.overlapShare()) >= s.min_overlap_share;
}

bool agrees(const Judged& h, const MergeSettings& s, double metres_per_cell) {
  return agreesBarAcross(h, s) && std::min(h.ij.across, h.ji.across) * metres_per_cell >= s.min_wall_across;
}

// Two placements of one grid more than 2 deg or two conflict margins (at the grid's centre) apart: another place,
// not the same one refined to a slightly different optimum.
bool elsewhere(const cv::Matx23d& a, const cv::Matx23d& b, const cv::Point2d& centre, int margin_cells) {
  const double dyaw = std::remainder(std::atan2(a(1, 0), a(0, 0)) - std::atan2(b(1, 0), b(0, 0)), 2.0 * M_PI);
  const cv::Point2d pa(a(0, 0) * centre.x + a(0, 1) * centre.y + a(0, 2), a(1, 0) * centre.x + a(1, 1) * centre.y + a(1, 2));
  const cv::Point2d pb(b(0, 0) * centre.x + b(0, 1) * centre.y + b(0, 2), b(1, 0) * centre.x + b(1, 1) * centre.y + b(1, 2));
  return std::abs(dyaw) > 2.0 * M_PI / 180.0 || std::hypot(pa.x - pb.x, pa.y - pb.y) > 2.0 * margin_cells;
}

std::string summary(const char* what, const Judged& h, double m) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s (hits %.2f / %.2f, open space %.2f / %.2f, overlap %d / %d walls, %.0f / %.0f %%, "
                "%.1f / %.1f m across)", what, h.ij.hitShare(), h.ji.hitShare(), h.ij.conflictShare(), h.ji.conflictShare(),
                h.ij.overlap, h.ji.overlap, 100.0 * h.ij.overlapShare(), 100.0 * h.ji.overlapShare(), h.ij.across * m, h.ji.across * m);
  return buf;
}

}  // namespace

PairEstimate searchPair(const cv::Mat& cells_i, const cv::Mat& cells_j, double metres_per_cell, const MergeSettings& s,
                        int margin_cells, int evidence_cells) {
  SearchSettings ss;
  ss.cell = s.search_cell, ss.hypotheses = s.search_hypotheses, ss.occupied_threshold = s.occupied_threshold;
  const AgreementRule rule{s.occupied_threshold, margin_cells, evidence_cells, s.surface_cells};
  std::vector<Judged> judged;
  for (const SearchHypothesis& h : correlativeSearch(cells_i, cells_j, metres_per_cell, ss)) {
    Judged j;
    j.j_to_i = refineAlignment(cells_i, cells_j, h.j_to_i, s.occupied_threshold);
    cv::Matx23d inv;
    cv::invertAffineTransform(j.j_to_i, inv);
    j.ij = agreementOf(cells_i, cells_j, j.j_to_i, rule), j.ji = agreementOf(cells_j, cells_i, inv, rule);
    if (agreesBarAcross(j, s)) {
      AgreementRule measured = rule;
      measured.measure_across = true;
      j.ij = agreementOf(cells_i, cells_j, j.j_to_i, measured), j.ji = agreementOf(cells_j, cells_i, inv, measured);
    }
    judged.push_back(j);
  }
  PairEstimate e;
  e.scale = 1.0;
  if (judged.empty()) return e.reason = "search: no walls to search with", e;
  // The agreeing placement with the largest overlap; another place agreeing over half as much makes it ambiguous.
  auto overlap = [](const Judged& h) { return std::min(h.ij.overlap, h.ji.overlap); };
  const Judged* best = nullptr;
  for (const Judged& h : judged)
    if (agrees(h, s, metres_per_cell) && (!best || overlap(h) > overlap(*best))) best = &h;
  const cv::Point2d centre(0.5 * cells_j.cols, 0.5 * cells_j.rows);
  for (const Judged& h : judged)
    if (best && &h != best && agrees(h, s, metres_per_cell) && 2 * overlap(h) > overlap(*best) &&
        elsewhere(best->j_to_i, h.j_to_i, centre, margin_cells))
      return e.j_to_i = best->j_to_i, e.reason = summary("search: two places agree, ambiguous", *best, metres_per_cell), e;
  const Judged& top = best ? *best : judged.front();
  e.j_to_i = top.j_to_i;
  e.overlap_walls = std::min(top.ij.overlap, top.ji.overlap);
  e.conflict = std::max(top.ij.conflictShare(), top.ji.conflictShare());
  e.confidence = std::min(top.ij.hitShare(), top.ji.hitShare());  // the spanning tree's weight
  if (!best) return e.reason = summary("search: no placement agrees", top, metres_per_cell), e;
  e.ok = true;
  e.reason = summary("ok, by the correlative search", top, metres_per_cell);
  return e;
}

}  // namespace merging
}  // namespace fleet_mapping
