// Online, a first placement is kept and hard to undo, and small early maps fit in more than one place (the office's
// partition wall with its door, seen by robot1 from room 1 and by robot2 from room 2, agrees with itself perfectly
// turned round): a pair placed for the first time is held until the estimate finds it again at the same place once
// its overlap grew by confirm_growth (more walls seen by both that still agree; maps growing elsewhere are no
// evidence), in confirm_finds estimates in a row on maps whose walls stopped growing (robots standing still: no
// more evidence is coming soon), or on grids that stopped changing (finished maps).
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>

#include "fleet_mapping/merging/grid_image.h"
#include "fleet_mapping/merging/merging_pipeline.h"

namespace fleet_mapping {
namespace merging {

namespace {

std::string heldReason(const Pose2D& at, double overlap, double overlap_needed, int finds, int finds_needed) {
  char text[300];
  std::snprintf(text, sizeof text, "a first placement, held until found again at (%.2f m, %.2f m, %.1f deg) once the "
                "overlap grows (%.0f of %.0f walls), in %d estimates in a row on maps that stopped growing (%d so far) "
                "or on maps that stopped changing", at.x, at.y, at.yaw * 180.0 / M_PI, overlap, std::ceil(overlap_needed),
                finds_needed, finds);
  return text;
}

}  // namespace

size_t MergingPipeline::wallCells(size_t k) const {
  const cv::Mat& cells = features_[k].cells;
  return static_cast<size_t>(cv::countNonZero((cells >= s_.occupied_threshold) & (cells != kUnknownCell)));
}

bool MergingPipeline::pending(size_t i, size_t j) const {
  const auto c = candidates_.find({ids_[i], ids_[j]});
  return c != candidates_.end() && !c->second.confirmed;
}

void MergingPipeline::holdUntilConfirmed(size_t i, size_t j, PairRecord& record) {
  auto found = candidates_.find({ids_[i], ids_[j]});
  if (!record.estimate.ok) {  // a refusal ends a run of finds, not the candidate
    if (found != candidates_.end()) found->second.still_finds = 0;
    return;
  }
  const unsigned vi = cache_[ids_[i]].version, vj = cache_[ids_[j]].version;
  const size_t walls = wallCells(i) + wallCells(j);
  const double overlap = record.estimate.overlap_walls;
  const auto same_place = [&](const Pose2D& at) {
    return withinOffset(compose(inverse(at), record.i_T_j), s_.confirm_tolerance, s_.confirm_tolerance_angle);
  };
  if (found == candidates_.end() || !same_place(found->second.i_T_j)) {  // new, or elsewhere now
    found = candidates_.insert_or_assign({ids_[i], ids_[j]}, Candidate{record.i_T_j, vi, vj, overlap, walls, 0, false}).first;
  } else {
    Candidate& c = found->second;
    const bool unchanged = c.version_i == vi && c.version_j == vj;
    const bool still = std::abs(double(walls) - double(c.last_walls)) <= s_.confirm_still_share * double(walls);
    c.still_finds = still ? c.still_finds + 1 : 0;
    c.version_i = vi, c.version_j = vj, c.last_walls = walls;
    c.confirmed = c.confirmed || unchanged || overlap >= (1.0 + s_.confirm_growth) * c.overlap || c.still_finds >= s_.confirm_finds;
  }
  const Candidate& c = found->second;
  if (c.confirmed) return;
  record.estimate.ok = false;
  record.estimate.reason = heldReason(c.i_T_j, overlap, (1.0 + s_.confirm_growth) * c.overlap, c.still_finds, s_.confirm_finds) +
                           "; " + record.estimate.reason;
}

}  // namespace merging
}  // namespace fleet_mapping
