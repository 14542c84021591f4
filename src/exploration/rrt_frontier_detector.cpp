#include "fleet_mapping/exploration/rrt_frontier_detector.h"

#include <algorithm>
#include <cmath>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace exploration {
namespace {

// The map's extent in map-frame metres (its corners).
void extent(const OccupancyGridData& g, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
  lo = hi = g.fromGrid({0, 0});
  for (const Eigen::Vector2d& q : {Eigen::Vector2d(g.width, 0), Eigen::Vector2d(0, g.height), Eigen::Vector2d(g.width, g.height)}) {
    const Eigen::Vector2d p = g.fromGrid(q * g.resolution);
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
}

}  // namespace

void RrtSettings::validate() const {
  require(eta > 0.0 && eta < 100.0, "rrt eta", "must be in (0, 100) m");
  require(free_space_seeds >= 0, "rrt free_space_seeds", "must be >= 0");
}

RrtFrontierDetector::RrtFrontierDetector(const RrtSettings& s) : s_(s), rng_(s.seed) { s_.validate(); }

void RrtFrontierDetector::reset(const OccupancyGridData& g, const std::vector<Eigen::Vector2d>& roots) {
  nodes_.clear(), parents_.clear(), roots_ = roots;
  rebucket(g);
  for (const Eigen::Vector2d& r : roots) add(r, -1);
  if (s_.reset_after_frontier || s_.free_space_seeds == 0 || nodes_.empty() || g.data.size() != g.cells()) return;
  // Known free space joined to the robots: grown from them over free cells only, a few of its cells become roots.
  std::vector<Eigen::Vector2d> reached;
  for (int tries = 0; tries < 50 * s_.free_space_seeds && static_cast<int>(reached.size()) < s_.free_space_seeds; ++tries) {
    std::uniform_int_distribution<int> pick(0, static_cast<int>(nodes_.size()) - 1);
    const int from = pick(rng_);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI);
    const double a = angle(rng_);
    const Eigen::Vector2d to = nodes_[from] + s_.eta * Eigen::Vector2d(std::cos(a), std::sin(a));
    Eigen::Vector2d last;
    if (walk(g, nodes_[from], to, last) == Step::Free) add(to, from), reached.push_back(to);
  }
}

void RrtFrontierDetector::rebucket(const OccupancyGridData& g) {
  Eigen::Vector2d hi;
  extent(g, lo_, hi);
  bucket_ = 2.0 * s_.eta;
  bw_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo_.x()) / bucket_)));
  bh_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo_.y()) / bucket_)));
  buckets_.assign(static_cast<size_t>(bw_) * bh_, {});
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const int bx = std::clamp(static_cast<int>((nodes_[i].x() - lo_.x()) / bucket_), 0, bw_ - 1);
    const int by = std::clamp(static_cast<int>((nodes_[i].y() - lo_.y()) / bucket_), 0, bh_ - 1);
    buckets_[static_cast<size_t>(by) * bw_ + bx].push_back(static_cast<int>(i));
  }
}

void RrtFrontierDetector::add(const Eigen::Vector2d& p, int parent) {
  nodes_.push_back(p), parents_.push_back(parent);
  const int bx = std::clamp(static_cast<int>((p.x() - lo_.x()) / bucket_), 0, bw_ - 1);
  const int by = std::clamp(static_cast<int>((p.y() - lo_.y()) / bucket_), 0, bh_ - 1);
  buckets_[static_cast<size_t>(by) * bw_ + bx].push_back(static_cast<int>(nodes_.size() - 1));
}

// Rings of buckets around p's, until the ring is farther than the best node found.
int RrtFrontierDetector::nearest(const Eigen::Vector2d& p) const {
  const int cx = std::clamp(static_cast<int>((p.x() - lo_.x()) / bucket_), 0, bw_ - 1);
  const int cy = std::clamp(static_cast<int>((p.y() - lo_.y()) / bucket_), 0, bh_ - 1);
  int best = -1;
  double best_d2 = 1e300;
  for (int r = 0; r < std::max(bw_, bh_); ++r) {
    if (best >= 0 && (r - 1) * bucket_ > std::sqrt(best_d2)) break;
    for (int by = std::max(0, cy - r); by <= std::min(bh_ - 1, cy + r); ++by) {
      const int step = (by == cy - r || by == cy + r) ? 1 : 2 * r;  // a ring: whole top and bottom rows, else its ends
      for (int bx = cx - r; bx <= cx + r; bx += std::max(1, step)) {
        if (bx < 0 || bx >= bw_) continue;
        for (int i : buckets_[static_cast<size_t>(by) * bw_ + bx]) {
          const double d2 = (nodes_[i] - p).squaredNorm();
          if (d2 < best_d2) best_d2 = d2, best = i;
        }
      }
    }
  }
  return best;
}

// The cells from a to b (half-cell steps): the first obstacle or unknown cell decides; last_free: the last free point.
RrtFrontierDetector::Step RrtFrontierDetector::walk(const OccupancyGridData& g, const Eigen::Vector2d& a,
                                                    const Eigen::Vector2d& b, Eigen::Vector2d& last_free) const {
  const double len = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(2.0 * len / g.resolution)));
  last_free = a;
  for (int i = 1; i <= steps; ++i) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / steps);
    const Eigen::Vector2i c = g.cellOf(p);
    if (!g.inside(c.x(), c.y()) || isUnknown(g.at(c.x(), c.y()))) return Step::Unknown;
    if (isOccupied(g.at(c.x(), c.y()))) return Step::Obstacle;
    last_free = p;
  }
  return Step::Free;
}

std::vector<Eigen::Vector2d> RrtFrontierDetector::grow(const OccupancyGridData& g, int iterations) {
  std::vector<Eigen::Vector2d> found;
  if (g.width <= 0 || g.height <= 0 || g.data.size() != g.cells() || nodes_.empty()) return found;
  Eigen::Vector2d lo, hi;
  extent(g, lo, hi);
  if ((lo - lo_).norm() > 1e-9 || std::ceil((hi.x() - lo.x()) / bucket_) != bw_ || std::ceil((hi.y() - lo.y()) / bucket_) != bh_)
    rebucket(g);  // the map grew or moved
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y());
  for (int it = 0; it < iterations; ++it) {
    const Eigen::Vector2d sample(ux(rng_), uy(rng_));
    const int near = nearest(sample);
    const Eigen::Vector2d d = sample - nodes_[near];
    const Eigen::Vector2d next = d.norm() <= s_.eta ? sample : Eigen::Vector2d(nodes_[near] + d.normalized() * s_.eta);
    Eigen::Vector2d last_free;
    const Step step = walk(g, nodes_[near], next, last_free);
    if (step == Step::Free) add(next, near);
    if (step != Step::Unknown) continue;
    found.push_back(last_free);
    if (s_.reset_after_frontier) reset(g, roots_);
  }
  return found;
}

}  // namespace exploration
}  // namespace fleet_mapping
