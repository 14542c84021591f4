#pragma once
// Map merging in three calls, as m-explore's MergingPipeline: feed the grids, estimate (or set) where each
// grid's frame lies in the global frame, compose the merged grid. Metres and radians throughout; a grid
// left out says why. A wrong merge is worse than none: doubtful pairs are refused.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fleet_mapping/common/occupancy_grid.h"
#include "fleet_mapping/common/pose2d.h"
#include "fleet_mapping/merging/grid_composer.h"
#include "fleet_mapping/merging/merge_settings.h"
#include "fleet_mapping/merging/pair_estimator.h"
#include "fleet_mapping/merging/transform_graph.h"
#include "fleet_mapping/merging/wall_agreement.h"

namespace fleet_mapping {
namespace merging {

struct GridResult {
  bool merged = false;
  Pose2D global_T_grid;     // the grid's frame in the global frame, its points first scaled by `scale`
  double scale = 1.0;       // the grid's metres are this many global metres (1 unless a scale was estimated)
  double confidence = 0.0;  // of the match that placed it (the root and known poses: 0)
  std::string reason;       // "global frame", "placed from grid 2", "known pose", or why it was left out
};

struct PairRecord {
  size_t i = 0, j = 0;
  PairEstimate estimate;
  Pose2D i_T_j;  // grid j's frame in grid i's frame, metres: the estimate, also when it was refused (from the
                 // identity pixel transform when no transform was fitted at all); j's points first scaled by j_scale
  double j_scale = 1.0;
};

class MergingPipeline {
 public:
  explicit MergingPipeline(const MergeSettings& s);
  // The grids; unusable ones are left out with the reason. Fixes the common resolution. With ids (one per grid,
  // e.g. robot names) the pipeline keeps what it computed across feeds: a grid fed again unchanged is not prepared
  // again, a pair of unchanged grids not estimated again, and a placed pair one of whose grids changed keeps its
  // transform while the grids still agree under it (new evidence against it: estimated again).
  void feed(const std::vector<OccupancyGridData>& grids, const std::vector<std::string>& ids = {});
  // Unknown initial poses: pairwise ORB estimates (the correlative search where ORB fails), the largest connected
  // component, its maximum spanning tree walked from `reference` (or the component's first grid). With ids, a pair
  // that would move two grids placed before, whose placements every overlapping grid still agrees with, is refused
  // (keep_placements: accepted once, a placement stays unless new evidence contradicts it). A grid whose
  // placement contradicts another placed grid it overlaps (more than max_conflict of the walls in the other's open
  // space) is left out, and so are the grids placed through it. True when two or more grids are merged.
  bool estimateTransforms(size_t reference = 0);
  // Known initial poses: each grid's frame in the global frame; nullopt (or not finite, or beyond 10 km) leaves a grid out.
  void setTransforms(const std::vector<std::optional<Pose2D>>& global_T_grid);
  // The merged grid in the global frame at resolution(); empty when nothing is merged (or more than 2^26 cells).
  OccupancyGridData composeGrids() const;

  // The merged grids (cropped, at resolution()) and where they lie; index k of results() for each.
  std::vector<PlacedGrid> placedGrids(std::vector<size_t>* indices = nullptr) const;
  const std::vector<GridResult>& results() const { return results_; }
  const std::vector<PairRecord>& pairs() const { return pairs_; }
  double resolution() const { return resolution_; }
  size_t mergedCount() const;
  size_t reusedPairs() const { return reused_pairs_; }  // last estimate: unchanged pairs not estimated again
  size_t keptPairs() const { return kept_pairs_; }      // and placed pairs kept after a grid changed

 private:
  // A pixel transform between the two grids -> metres (j's frame in i's frame), and back.
  Pose2D metric(const cv::Matx23d& j_to_i, const OccupancyGridData& gi, const OccupancyGridData& gj) const;
  cv::Matx23d pixels(const Pose2D& i_T_j, const OccupancyGridData& gi, const OccupancyGridData& gj, double j_scale = 1.0) const;
  void prepareEstimation();                          // coarse_, features_ and the check's cell counts
  PairRecord estimate(size_t i, size_t j, bool strict = false) const;  // ORB, then the correlative search (strict:
                                                                      // the changed-building rule asks for more overlap)
  PairRecord cachedEstimate(size_t i, size_t j);     // from the cache when it can (see feed)
  PairRecord storedOrFreshEstimate(size_t i, size_t j, bool first);
  void placeAlongTree(const SpanningTree& tree, const std::vector<size_t>& edge_pair);
  // Grid g's walls against grid k's, each where the result puts it (the cycle check and the kept placements).
  MutualAgreement agreementBetween(size_t k, const GridResult& at_k, size_t g, const GridResult& at_g) const;
  bool contradicted(const MutualAgreement& a) const;  // enough overlap and too many walls in the other's open space
  std::string contradiction(size_t grid, size_t parent) const;  // "" when it agrees with every placed grid
  // Accepted once, a placement stays unless contradicted: a pair that would move two grids whose kept placements
  // the walls still agree with (placement_memory.cpp).
  std::vector<bool> keptPlacementsHold() const;
  void refuseAgainstKept();
  void rememberPlacements();
  // Online, a first placement is held until found again at the same place on grown (or finished) grids
  // (first_placement.cpp).
  void holdUntilConfirmed(size_t i, size_t j, PairRecord& record);
  bool pending(size_t i, size_t j) const;  // found once and not confirmed yet
  size_t wallCells(size_t k) const;        // of its estimation grid
  std::string bestRefusal(size_t grid) const;                             // why its best pair failed

  MergeSettings s_;
  double resolution_ = 0.0;
  std::vector<OccupancyGridData> prepared_;  // cropped to the known area at resolution_; empty: unusable
  std::vector<GridResult> results_;
  std::vector<PairRecord> pairs_;
  struct CachedGrid {
    uint64_t fingerprint = 0;
    double resolution = 0.0;
    unsigned version = 0;  // counts its changes
    OccupancyGridData prepared, coarse;
    GridFeatures features;
  };
  struct CachedPair {
    unsigned version_i = 0, version_j = 0;
    PairRecord record;
  };
  bool keptStillAgrees(size_t i, size_t j, PairRecord& record) const;  // a placed pair re-checked on changed grids
  std::vector<std::string> ids_;                    // of the grids fed last ("" without ids)
  std::map<std::string, CachedGrid> cache_;
  std::map<std::pair<std::string, std::string>, CachedPair> pair_cache_;
  std::map<std::string, Pose2D> kept_placements_;  // by id: where the last estimate placed each grid (scale 1)
  struct Candidate {                               // a first placement where it was first found
    Pose2D i_T_j;
    unsigned version_i = 0, version_j = 0;
    double overlap = 0.0;                          // the estimate's overlap (wall cells) then
    size_t last_walls = 0;                         // both grids' wall cells at the last find
    int still_finds = 0;                           // finds in a row on walls that stopped growing
    bool confirmed = false;
  };
  std::map<std::pair<std::string, std::string>, Candidate> candidates_;
  size_t reused_pairs_ = 0, kept_pairs_ = 0;       // last estimate: pairs taken from the cache, placed pairs kept
  std::vector<OccupancyGridData> scaled_;  // a placed grid at its estimated scale (empty at scale 1)
  std::vector<OccupancyGridData> coarse_;  // what pairs are estimated on (max-pooled to estimation_resolution)
  std::vector<GridFeatures> features_;
  double coarse_resolution_ = 0.0;
  int margin_ = 1, evidence_ = 0;          // conflict_margin, evidence_range in coarse cells
  int first_evidence_ = 0;                 // first_placement_evidence_range in coarse cells
  int evidenceCells(double range) const;   // 0 (anywhere) for a range <= 0
};

}  // namespace merging
}  // namespace fleet_mapping
