#include "fleet_mapping/merging/merging_pipeline.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "fleet_mapping/merging/grid_image.h"
#include "fleet_mapping/merging/transform_graph.h"
#include "fleet_mapping/merging/wall_agreement.h"

namespace fleet_mapping {
namespace merging {

MergingPipeline::MergingPipeline(const MergeSettings& s) : s_(s) { s_.validate(); }

constexpr double kMaxMergedCells = double(1 << 26);  // one grid resampled to the merged resolution (64 M cells)
constexpr double kMaxPoseMetres = 1e4;                // a known pose farther out is a mistake, not a building

namespace {

// FNV-1a over a grid's geometry and cells: equal for a grid fed again unchanged.
uint64_t fingerprintOf(const OccupancyGridData& g) {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* p, size_t n) {
    const auto* b = static_cast<const uint8_t*>(p);
    for (size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 1099511628211ull;
  };
  const double geometry[5] = {double(g.width), double(g.height), g.resolution, g.origin.x(), g.origin.y()};
  mix(geometry, sizeof geometry);
  mix(g.data.data(), g.data.size());
  return h;
}

}  // namespace

void MergingPipeline::feed(const std::vector<OccupancyGridData>& grids, const std::vector<std::string>& ids) {
  ids_ = ids.size() == grids.size() ? ids : std::vector<std::string>(grids.size());
  prepared_.assign(grids.size(), {});
  scaled_.clear();
  results_.assign(grids.size(), {});
  pairs_.clear();
  resolution_ = s_.resolution;
  for (size_t k = 0; k < grids.size(); ++k) {
    const std::string problem = gridProblem(grids[k]);
    if (!problem.empty()) {
      results_[k].reason = "rejected: " + problem;
      continue;
    }
    if (resolution_ <= 0.0) resolution_ = grids[k].resolution;  // the first usable grid's
    const double scale = grids[k].resolution / resolution_;
    if (grids[k].width * scale * grids[k].height * scale > kMaxMergedCells) {
      results_[k].reason = "rejected: " + std::to_string(grids[k].width) + "x" + std::to_string(grids[k].height) +
                           " cells of " + std::to_string(grids[k].resolution) + " m make more than 2^26 cells at the merged resolution";
      continue;
    }
    results_[k].reason = "not estimated yet";
    if (ids_[k].empty()) {
      prepared_[k] = resampled(cropToKnown(grids[k], s_.crop_padding), resolution_);
      continue;
    }
    CachedGrid& c = cache_[ids_[k]];
    const uint64_t f = fingerprintOf(grids[k]);
    if (c.fingerprint != f || c.resolution != resolution_ || c.prepared.data.empty()) {
      c.fingerprint = f, c.resolution = resolution_, ++c.version;
      c.prepared = resampled(cropToKnown(grids[k], s_.crop_padding), resolution_);
      c.coarse = {}, c.features = {};
    }
    prepared_[k] = c.prepared;
  }
}

Pose2D MergingPipeline::metric(const cv::Matx23d& A, const OccupancyGridData& gi, const OccupancyGridData& gj) const {
  // p_i = o_i + r (A q_j + h) with q_j = (p_j - o_j) / r - h, h the half-cell, A = k R: a rotation and a
  // translation of j's points scaled by k (k = 1 unless a scale was estimated).
  const double r = gi.resolution, yaw = std::atan2(A(1, 0), A(0, 0)), c = std::cos(yaw), s = std::sin(yaw);
  const double k = std::hypot(A(0, 0), A(1, 0));
  const Eigen::Vector2d h(0.5 * r, 0.5 * r), oj = k * (gj.origin + h);
  const Eigen::Vector2d t = gi.origin + r * Eigen::Vector2d(A(0, 2), A(1, 2)) + h -
                            Eigen::Vector2d(c * oj.x() - s * oj.y(), s * oj.x() + c * oj.y());
  return {t.x(), t.y(), yaw};
}

cv::Matx23d MergingPipeline::pixels(const Pose2D& i_T_j, const OccupancyGridData& gi, const OccupancyGridData& gj,
                                    double k) const {
  // metric()'s inverse: A t = (t - o_i - h + k R (o_j + h)) / r, A = k R.
  const double r = gi.resolution, c = std::cos(i_T_j.yaw), s = std::sin(i_T_j.yaw);
  const Eigen::Vector2d h(0.5 * r, 0.5 * r), oj = k * (gj.origin + h);
  const Eigen::Vector2d t = (Eigen::Vector2d(i_T_j.x, i_T_j.y) - gi.origin - h + Eigen::Vector2d(c * oj.x() - s * oj.y(), s * oj.x() + c * oj.y())) / r;
  return {k * c, -k * s, t.x(), k * s, k * c, t.y()};
}

void MergingPipeline::prepareEstimation() {
  // Fine grids are estimated on a max-pooled copy (walls kept): ORB needs walls thicker than a pixel.
  const int factor = std::max(1, static_cast<int>(std::floor(s_.estimation_resolution / resolution_ + 1e-9)));
  coarse_.assign(prepared_.size(), {});
  features_.assign(prepared_.size(), {});
  for (size_t k = 0; k < prepared_.size(); ++k) {
    if (prepared_[k].data.empty()) continue;
    CachedGrid* c = ids_[k].empty() ? nullptr : &cache_[ids_[k]];
    if (c && !c->coarse.data.empty() && c->coarse.resolution == resolution_ * factor) {
      coarse_[k] = c->coarse, features_[k] = c->features;
      continue;
    }
    coarse_[k] = maxPooled(prepared_[k], factor), features_[k] = detectFeatures(cellImage(coarse_[k]), s_);
    if (c) c->coarse = coarse_[k], c->features = features_[k];
  }
  coarse_resolution_ = resolution_ * factor;
  margin_ = std::max(1, static_cast<int>(std::lround(s_.conflict_margin / coarse_resolution_)));
  evidence_ = evidenceCells(s_.evidence_range);
  first_evidence_ = evidenceCells(s_.first_placement_evidence_range);
}

PairRecord MergingPipeline::cachedEstimate(size_t i, size_t j) {
  if (ids_[i].empty() || ids_[j].empty()) return estimate(i, j);
  // Not both placed before: a first placement, and a kept one is hard to undo (strict_first_placement).
  const bool first = !kept_placements_.count(ids_[i]) || !kept_placements_.count(ids_[j]);
  PairRecord record = storedOrFreshEstimate(i, j, first);
  if (first && s_.confirm_first_placement) holdUntilConfirmed(i, j, record);
  return record;
}

PairRecord MergingPipeline::storedOrFreshEstimate(size_t i, size_t j, bool first) {
  const unsigned vi = cache_[ids_[i]].version, vj = cache_[ids_[j]].version;
  auto found = pair_cache_.find({ids_[i], ids_[j]});
  if (found != pair_cache_.end()) {
    CachedPair& c = found->second;
    if (c.version_i == vi && c.version_j == vj) {
      ++reused_pairs_, c.record.i = i, c.record.j = j;
      return c.record;
    }
    PairRecord kept = c.record;  // accepted once: stays unless the walls now disagree (a held one is searched again)
    if (kept.estimate.ok && !pending(i, j) && keptStillAgrees(i, j, kept)) {
      ++kept_pairs_, c = {vi, vj, kept};
      return kept;
    }
  }
  const PairRecord fresh = estimate(i, j, s_.strict_first_placement && first);
  pair_cache_[{ids_[i], ids_[j]}] = {vi, vj, fresh};
  return fresh;
}

int MergingPipeline::evidenceCells(double range) const {
  return range > 0.0 ? std::max(margin_ + 1, static_cast<int>(std::lround(range / coarse_resolution_))) : 0;
}

PairRecord MergingPipeline::estimate(size_t i, size_t j, bool strict) const {
  const int evidence = strict ? first_evidence_ : evidence_;  // a first placement online: a robot's free space counts
  PairRecord p{i, j, estimatePair(features_[i], features_[j], s_, margin_, evidence), {}};
  if (!p.estimate.ok && s_.search) {  // keypoints failed: placements that do not need them
    MergeSettings rules = s_;
    if (strict) rules.changed_building = s_.changed_building && s_.first_placement_overlap > 0.0,
                rules.changed_overlap_factor = std::max(s_.changed_overlap_factor, s_.first_placement_overlap),
                rules.strict_overlap_factor = std::max(s_.strict_overlap_factor, s_.first_placement_strict_overlap);
    const PairEstimate searched = searchPair(features_[i].cells, features_[j].cells, coarse_resolution_, rules, margin_, evidence);
    if (searched.ok) p.estimate = searched;
    else p.estimate.reason += "; " + searched.reason;
  }
  if (strict && !p.estimate.ok) p.estimate.reason += " (a first placement online: it needs more overlap)";
  p.i_T_j = metric(p.estimate.j_to_i, coarse_[i], coarse_[j]);
  p.j_scale = p.estimate.scaled ? p.estimate.scale : 1.0;
  return p;
}

bool MergingPipeline::keptStillAgrees(size_t i, size_t j, PairRecord& record) const {
  const cv::Matx23d T = pixels(record.i_T_j, coarse_[i], coarse_[j], record.j_scale);
  const MutualAgreement a = mutualAgreement(features_[i].cells, features_[j].cells, T, {s_.occupied_threshold, margin_, evidence_, 0});
  if (a.overlap() < s_.min_overlap_walls || a.conflictShare() > s_.max_conflict) return false;
  record.i = i, record.j = j, record.estimate.j_to_i = T, record.estimate.conflict = a.conflictShare();
  record.estimate.overlap_walls = a.overlap();
  return true;
}

bool MergingPipeline::estimateTransforms(size_t reference) {
  pairs_.clear();
  reused_pairs_ = kept_pairs_ = 0;
  if (!(resolution_ > 0.0)) return false;  // no usable grid was fed: each says why already
  prepareEstimation();
  std::vector<PairEdge> edges;
  std::vector<size_t> edge_pair;
  for (size_t i = 0; i < prepared_.size(); ++i)
    for (size_t j = i + 1; j < prepared_.size(); ++j) {
      if (prepared_[i].data.empty() || prepared_[j].data.empty()) continue;
      pairs_.push_back(cachedEstimate(i, j));
    }
  refuseAgainstKept();
  for (size_t k = 0; k < pairs_.size(); ++k)
    if (pairs_[k].estimate.ok) edges.push_back({pairs_[k].i, pairs_[k].j, pairs_[k].estimate.confidence}), edge_pair.push_back(k);
  placeAlongTree(maximumSpanningTree(prepared_.size(), edges, reference), edge_pair);
  rememberPlacements();
  return mergedCount() >= 2;
}

void MergingPipeline::placeAlongTree(const SpanningTree& tree, const std::vector<size_t>& edge_pair) {
  for (size_t k = 0; k < prepared_.size(); ++k) {
    GridResult& r = results_[k];
    if (prepared_[k].data.empty()) continue;
    r = GridResult{};
    r.reason = "no confident match joins it to the merged grids" + bestRefusal(k);
  }
  for (size_t g : tree.order) {
    GridResult& r = results_[g];
    if (prepared_[g].data.empty()) continue;
    if (g == tree.root) {
      r.merged = true, r.global_T_grid = {}, r.reason = "global frame";
      continue;
    }
    const size_t parent = static_cast<size_t>(tree.parent[g]);
    if (!results_[parent].merged) {
      r.reason = "left out with grid " + std::to_string(parent) + ", which placed it";
      continue;
    }
    const PairRecord& p = pairs_[edge_pair[tree.via[g]]];
    // g's scaled points in the parent's (scaled) frame: the pair's transform, or its inverse (scale 1 / j_scale).
    const double k = p.i == parent ? p.j_scale : 1.0 / p.j_scale;
    Pose2D parent_T_g = p.i == parent ? p.i_T_j : inverse(p.i_T_j);
    if (p.i != parent) parent_T_g.x *= k, parent_T_g.y *= k;
    const double ps = results_[parent].scale;
    r.scale = ps * k;
    r.global_T_grid = compose(results_[parent].global_T_grid, {ps * parent_T_g.x, ps * parent_T_g.y, parent_T_g.yaw});
    r.confidence = p.estimate.confidence;
    r.reason = contradiction(g, parent);
    r.merged = r.reason.empty();
    if (r.merged) r.reason = "placed from grid " + std::to_string(parent);
  }
  scaled_.assign(prepared_.size(), {});
  for (size_t k = 0; k < prepared_.size(); ++k)
    if (results_[k].merged && results_[k].scale != 1.0) {  // its cells at the estimated scale, for composition
      scaled_[k] = prepared_[k];
      scaled_[k].resolution *= results_[k].scale, scaled_[k].origin *= results_[k].scale;
    }
}

MutualAgreement MergingPipeline::agreementBetween(size_t k, const GridResult& at_k, size_t g, const GridResult& at_g) const {
  // g's points in k's unscaled frame: k_T_g's translation over k's scale, g's points scaled by scale_g / scale_k.
  Pose2D k_T_g = compose(inverse(at_k.global_T_grid), at_g.global_T_grid);
  k_T_g.x /= at_k.scale, k_T_g.y /= at_k.scale;
  const cv::Matx23d T = pixels(k_T_g, coarse_[k], coarse_[g], at_g.scale / at_k.scale);
  return mutualAgreement(features_[k].cells, features_[g].cells, T, {s_.occupied_threshold, margin_, evidence_, 0});
}

bool MergingPipeline::contradicted(const MutualAgreement& a) const {
  return a.overlap() >= s_.min_overlap_walls && a.conflictShare() > s_.max_conflict;
}

std::string MergingPipeline::contradiction(size_t g, size_t parent) const {
  // The cycle check: placed from its parent, g must agree with every other grid placed so far that it overlaps.
  for (size_t k = 0; k < results_.size(); ++k) {
    if (k == g || k == parent || !results_[k].merged) continue;
    const MutualAgreement a = agreementBetween(k, results_[k], g, results_[g]);
    if (contradicted(a))
      return "placed from grid " + std::to_string(parent) + " it contradicts grid " + std::to_string(k) + ": " +
             std::to_string(static_cast<int>(std::lround(100.0 * a.conflictShare()))) + " % of the walls land in the other's open space";
  }
  return "";
}

void MergingPipeline::setTransforms(const std::vector<std::optional<Pose2D>>& poses) {
  scaled_.clear();
  for (size_t k = 0; k < prepared_.size(); ++k) {
    if (prepared_[k].data.empty()) continue;
    GridResult& r = results_[k];
    r = GridResult{};
    const bool given = k < poses.size() && poses[k] && std::isfinite(poses[k]->x) && std::isfinite(poses[k]->y) &&
                       std::isfinite(poses[k]->yaw);
    const bool near = given && std::abs(poses[k]->x) <= kMaxPoseMetres && std::abs(poses[k]->y) <= kMaxPoseMetres;
    r.merged = near;
    r.reason = near ? "known pose" : given ? "known pose more than 10 km from the global origin" : "no initial pose given";
    if (given) r.global_T_grid = *poses[k];
  }
}

std::string MergingPipeline::bestRefusal(size_t k) const {
  const PairRecord* best = nullptr;  // the most confident pair of grid k
  for (const auto& p : pairs_)
    if ((p.i == k || p.j == k) && (!best || p.estimate.confidence > best->estimate.confidence)) best = &p;
  if (!best) return "";
  return " (best: with grid " + std::to_string(best->i == k ? best->j : best->i) + ", " + best->estimate.reason + ")";
}

size_t MergingPipeline::mergedCount() const {
  size_t n = 0;
  for (const auto& r : results_) n += r.merged ? 1 : 0;
  return n;
}

std::vector<PlacedGrid> MergingPipeline::placedGrids(std::vector<size_t>* indices) const {
  std::vector<PlacedGrid> placed;
  for (size_t k = 0; k < prepared_.size(); ++k)
    if (results_[k].merged) {
      placed.push_back({k < scaled_.size() && !scaled_[k].data.empty() ? &scaled_[k] : &prepared_[k], results_[k].global_T_grid});
      if (indices) indices->push_back(k);
    }
  return placed;
}

OccupancyGridData MergingPipeline::composeGrids() const {
  return merging::composeGrids(placedGrids(), resolution_, s_.composition);
}

}  // namespace merging
}  // namespace fleet_mapping
