#include "fleet_mapping/mapping/scan_matcher.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace mapping {

void MatcherSettings::validate() const {
  require(linear_window >= 0.0 && linear_window <= 1.0, "linear_window", "must be in [0, 1] m");
  require(angular_window >= 0.0 && angular_window <= 0.5, "angular_window", "must be in [0, 0.5] rad");
  require(angular_step > 0.0, "angular_step", "must be > 0 rad");
  require(sigma > 0.0, "sigma", "must be > 0 m");
  require(min_score > 0.0 && min_score < 1.0, "min_score", "must be in (0, 1)");
  require(min_points > 0 && max_points >= min_points, "max_points", "must be >= min_points > 0");
  require(prior_weight >= 0.0, "prior_weight", "must be >= 0");
  require(ambiguity > 0.0, "ambiguity", "must be > 0 m");
  require(max_range > 0.0, "max_range", "must be > 0 m");
  require(search_block >= 1 && search_block <= 64, "search_block", "must be in [1, 64] cells");
}

ScanMatcher::ScanMatcher(const MatcherSettings& s) : s_(s) { s_.validate(); }

namespace {

// Score field over a window of the grid: exp(-d^2 / 2 sigma^2) of the distance to the nearest occupied cell.
struct ScoreField {
  int x0 = 0, y0 = 0, w = 0, h = 0;
  cv::Mat score;  // CV_32F
  cv::Mat known;  // CV_8U: 1 where the map has seen the cell (within reach of the point)
  size_t occupied = 0;
  bool isKnown(int ix, int iy) const {
    const int lx = ix - x0, ly = iy - y0;
    return lx >= 0 && ly >= 0 && lx < w && ly < h && known.at<uint8_t>(ly, lx);
  }
};

ScoreField buildField(const TiledGrid& grid, int x0, int y0, int x1, int y1, int occupied_above, double sigma) {
  ScoreField f;
  f.x0 = x0, f.y0 = y0, f.w = x1 - x0, f.h = y1 - y0;
  cv::Mat cells(f.h, f.w, CV_8S);
  grid.readWindow(x0, y0, f.w, f.h, cells.ptr<int8_t>());
  cv::Mat occupied = cells > occupied_above;  // never unknown: kUnknown is the lowest value
  f.known = cells != TiledGrid::kUnknown;
  f.occupied = static_cast<size_t>(cv::countNonZero(occupied));
  const cv::Mat free_mask = ~occupied;
  // A point in unknown space says nothing: "known" reaches a few sigma past the mapped cells.
  const int grow = static_cast<int>(std::ceil(3.0 * sigma / grid.resolution()));
  cv::dilate(f.known, f.known, cv::Mat::ones(2 * grow + 1, 2 * grow + 1, CV_8U));
  cv::Mat dist;
  cv::distanceTransform(free_mask, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const double k = -0.5 * grid.resolution() * grid.resolution() / (sigma * sigma);
  f.score = dist.mul(dist) * k;
  cv::exp(f.score, f.score);
  return f;
}

// The scan's cells at each tried rotation about the sensor, relative to the field's window: with the window's
// margin every candidate's cells lie inside it.
struct RotatedScan {
  double th = 0.0;
  std::vector<int> lx, ly;
};

std::vector<RotatedScan> rotations(const std::vector<Eigen::Vector2d>& pts, const Eigen::Vector2d& centre,
                                   const TiledGrid& grid, const ScoreField& f, int steps, double step) {
  std::vector<RotatedScan> out(2 * steps + 1);
  const double inv = 1.0 / grid.resolution();
  for (int a = -steps; a <= steps; ++a) {
    RotatedScan& r = out[a + steps];
    r.th = a * step;
    const double c = std::cos(r.th), s = std::sin(r.th);
    for (const auto& p : pts) {
      const Eigen::Vector2d d = p - centre;
      r.lx.push_back(static_cast<int>(std::floor((centre.x() + c * d.x() - s * d.y()) * inv)) - f.x0);
      r.ly.push_back(static_cast<int>(std::floor((centre.y() + s * d.x() + c * d.y()) * inv)) - f.y0);
    }
  }
  return out;
}

struct Candidate {
  double score = -1e300;
  int a = 0, tx = 0, ty = 0;  // rotation index, translation in cells
};

// Candidate scores (mean field value minus the odometry prior) and upper bounds over blocks of translations:
// a level's bound field holds the maximum over the side x side block, so no candidate in it scores higher
// (Olson 2009's multi-resolution search; Cartographer's precomputation grids). Sides: block, block / 4, ..., 1.
class CandidateScorer {
 public:
  CandidateScorer(const ScoreField& f, const std::vector<RotatedScan>& rots, size_t known, const MatcherSettings& s,
                  double res)
      : rots_(rots), known_(static_cast<double>(known)), lin_scale_(res / std::max(s.linear_window, res)),
        ang_scale_(1.0 / std::max(s.angular_window, s.angular_step)), prior_(s.prior_weight) {
    for (int side = s.search_block; side > 1; side = std::max(1, side / 4)) {
      // Anchored at the block's first cell; past the window's edge the maximum is over the cells inside it.
      Level l{side, cv::Mat()};
      cv::dilate(f.score, l.field, cv::Mat::ones(side, side, CV_8U), cv::Point(0, 0));
      levels_.push_back(l);
    }
    levels_.push_back({1, f.score});
  }
  size_t levels() const { return levels_.size(); }
  int side(size_t level) const { return levels_[level].side; }
  // The candidate's score at side 1; otherwise no candidate in [tx0, tx0 + side) x [ty0, ty0 + side) scores higher.
  double bound(size_t level, int a, int tx0, int ty0) const {
    const Level& l = levels_[level];
    const RotatedScan& r = rots_[a];
    const int stride = l.field.cols;
    const float* base = l.field.ptr<float>() + ty0 * stride + tx0;
    double sum = 0.0;
    for (size_t i = 0; i < r.lx.size(); ++i) sum += base[r.ly[i] * stride + r.lx[i]];
    auto nearest = [&l](int t0) { return std::max(0, std::max(t0, -(t0 + l.side - 1))); };  // |t| closest to 0
    return sum / known_ - prior_ * deviation(r.th, nearest(tx0), nearest(ty0));
  }
  double score(int a, int tx, int ty) const { return bound(levels_.size() - 1, a, tx, ty); }

 private:
  struct Level {
    int side;
    cv::Mat field;  // CV_32F; above side 1 the maximum over the side x side block starting at each cell
  };
  double deviation(double th, int tx, int ty) const { return std::hypot(tx, ty) * lin_scale_ + std::abs(th) * ang_scale_; }
  const std::vector<RotatedScan>& rots_;
  double known_;
  double lin_scale_, ang_scale_, prior_;
  std::vector<Level> levels_;
};

// The blocks of `level` starting in [tx0, tx1] x [ty0, ty1] at rotation a, with their bounds.
std::vector<Candidate> blocksIn(const CandidateScorer& sc, size_t level, int a, int tx0, int ty0, int tx1, int ty1) {
  std::vector<Candidate> out;
  for (int ty = ty0; ty <= ty1; ty += sc.side(level))
    for (int tx = tx0; tx <= tx1; tx += sc.side(level)) out.push_back({sc.bound(level, a, tx, ty), a, tx, ty});
  return out;
}

// The next level's blocks inside `block` (of `level`), clipped to the window [-lin, lin]^2.
std::vector<Candidate> childrenOf(const CandidateScorer& sc, size_t level, const Candidate& block, int lin) {
  const int last = sc.side(level) - 1;
  return blocksIn(sc, level + 1, block.a, block.tx, block.ty, std::min(block.tx + last, lin), std::min(block.ty + last, lin));
}

void byBoundDescending(std::vector<Candidate>& c) {
  std::sort(c.begin(), c.end(), [](const Candidate& x, const Candidate& y) { return x.score > y.score; });
}

// Depth first, best bound first: a block is opened only while its bound beats the best candidate so far.
void branch(const CandidateScorer& sc, size_t level, const Candidate& block, int lin, Candidate& best) {
  if (level + 1 == sc.levels()) {
    if (block.score > best.score) best = block;
    return;
  }
  std::vector<Candidate> children = childrenOf(sc, level, block, lin);
  byBoundDescending(children);
  for (const Candidate& c : children) {
    if (c.score <= best.score) break;
    branch(sc, level + 1, c, lin, best);
  }
}

// The best candidate over rotations x [-lin, lin]^2: the exhaustive search's result, scoring a fraction of them.
Candidate bestCandidate(const CandidateScorer& sc, int angles, int lin) {
  std::vector<Candidate> top;
  for (int a = 0; a < angles; ++a) {
    const std::vector<Candidate> blocks = blocksIn(sc, 0, a, -lin, -lin, lin, lin);
    top.insert(top.end(), blocks.begin(), blocks.end());
  }
  byBoundDescending(top);
  Candidate best;
  for (const Candidate& b : top) {
    if (b.score <= best.score) break;
    branch(sc, 0, b, lin, best);
  }
  return best;
}

Candidate exhaustiveBest(const CandidateScorer& sc, int angles, int lin) {
  Candidate best;
  for (int a = 0; a < angles; ++a)
    for (int ty = -lin; ty <= lin; ++ty)
      for (int tx = -lin; tx <= lin; ++tx) {
        const double v = sc.score(a, tx, ty);
        if (v > best.score) best = {v, a, tx, ty};
      }
  return best;
}

// A parabola through the best and its neighbouring rotations (same translation) gives the angle between steps.
double subStepAngle(const CandidateScorer& sc, const Candidate& best, int angles, double step) {
  if (best.a == 0 || best.a + 1 >= angles) return 0.0;
  const double a = sc.score(best.a - 1, best.tx, best.ty), b = best.score, c = sc.score(best.a + 1, best.tx, best.ty);
  const double denom = a - 2.0 * b + c;
  return denom < -1e-12 ? 0.5 * (a - c) / denom * step : 0.0;
}

// Every candidate at rotation a scoring at least `floor` within the block (blocks bounded below it skipped).
void collectAbove(const CandidateScorer& sc, size_t level, const Candidate& block, int lin, double floor,
                  std::vector<Candidate>& out) {
  if (block.score < floor) return;
  if (level + 1 == sc.levels()) return out.push_back(block);
  for (const Candidate& c : childrenOf(sc, level, block, lin)) collectAbove(sc, level + 1, c, lin, floor, out);
}

// Spread of the near-best translations at the best rotation: large along a direction = not pinned down.
Eigen::Matrix2d nearBestSpread(const CandidateScorer& sc, const Candidate& best, int lin, double res) {
  std::vector<Candidate> near;
  for (const Candidate& b : blocksIn(sc, 0, best.a, -lin, -lin, lin, lin)) collectAbove(sc, 0, b, lin, best.score - 0.02, near);
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const Candidate& c : near) {
    const Eigen::Vector2d d((c.tx - best.tx) * res, (c.ty - best.ty) * res);
    cov += d * d.transpose();
  }
  return cov / std::max<double>(1.0, near.size());
}

}  // namespace

MatchResult ScanMatcher::match(const std::vector<Eigen::Vector2d>& all, const Eigen::Vector2d& centre,
                               const TiledGrid& grid, int occupied_above) const {
  MatchResult res;
  if (static_cast<int>(all.size()) < s_.min_points) return res.why = "too few scan points", res;
  std::vector<Eigen::Vector2d> pts;
  const size_t stride = std::max<size_t>(1, all.size() / s_.max_points);
  for (size_t i = 0; i < all.size(); i += stride) pts.push_back(all[i]);
  // Window: the points' bounds plus the search reach (rotation sweeps points up to r * angular_window).
  const double res_m = grid.resolution();
  Eigen::Vector2d lo = pts[0], hi = pts[0];
  double reach = 0.0;
  for (const auto& p : pts) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p), reach = std::max(reach, (p - centre).norm());
  const double margin = s_.linear_window + reach * s_.angular_window + 3.0 * s_.sigma;
  const ScoreField field = buildField(grid, grid.cellOf(lo.x() - margin), grid.cellOf(lo.y() - margin),
                                      grid.cellOf(hi.x() + margin) + 1, grid.cellOf(hi.y() + margin) + 1,
                                      occupied_above, s_.sigma);
  if (static_cast<int>(field.occupied) < s_.min_map_cells) return res.why = "map too sparse here", res;
  size_t known_points = 0;  // scores are means over the points that land where the map knows something
  for (const auto& p : pts) known_points += field.isKnown(grid.cellOf(p.x()), grid.cellOf(p.y()));
  if (static_cast<int>(known_points) < s_.min_points) return res.why = "too few scan points on mapped ground", res;
  const int lin = static_cast<int>(std::lround(s_.linear_window / res_m));
  const int ang = static_cast<int>(std::lround(s_.angular_window / s_.angular_step));
  const std::vector<RotatedScan> rots = rotations(pts, centre, grid, field, ang, s_.angular_step);
  const CandidateScorer scorer(field, rots, s_.score_over_all_points ? pts.size() : known_points, s_, res_m);
  const int angles = static_cast<int>(rots.size());
  const Candidate best = s_.search_block > 1 ? bestCandidate(scorer, angles, lin) : exhaustiveBest(scorer, angles, lin);
  res.score = best.score;
  if (best.score < s_.min_score) return res.why = "best score below min_score", res;
  const double th = rots[best.a].th + subStepAngle(scorer, best, angles, s_.angular_step);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(nearBestSpread(scorer, best, lin, res_m));
  const Eigen::Vector2d t(best.tx * res_m, best.ty * res_m);
  Eigen::Vector2d kept = Eigen::Vector2d::Zero();
  res.pinned_x = res.pinned_y = true;
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector2d axis = eig.eigenvectors().col(k);
    if (std::sqrt(std::max(0.0, eig.eigenvalues()[k])) <= s_.ambiguity) {
      kept += axis.dot(t) * axis;
      continue;
    }
    if (std::abs(axis.x()) > 0.5) res.pinned_x = false;
    if (std::abs(axis.y()) > 0.5) res.pinned_y = false;
  }
  // p' = centre + R (p - centre) + kept  =>  t = centre - R centre + kept
  const double c = std::cos(th), s = std::sin(th);
  res.correction = {centre.x() - (c * centre.x() - s * centre.y()) + kept.x(),
                    centre.y() - (s * centre.x() + c * centre.y()) + kept.y(), th};
  res.ok = true;
  return res;
}

}  // namespace mapping
}  // namespace fleet_mapping
