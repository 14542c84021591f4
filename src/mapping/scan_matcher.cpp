#include "fleet_mapping/mapping/scan_matcher.h"

#include <Eigen/Eigenvalues>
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
  float at(int ix, int iy) const {
    const int lx = ix - x0, ly = iy - y0;
    return (lx < 0 || ly < 0 || lx >= w || ly >= h) ? 0.0f : score.at<float>(ly, lx);
  }
};

ScoreField buildField(const TiledGrid& grid, int x0, int y0, int x1, int y1, int occupied_above, double sigma) {
  ScoreField f;
  f.x0 = x0, f.y0 = y0, f.w = x1 - x0, f.h = y1 - y0;
  cv::Mat free_mask(f.h, f.w, CV_8U, cv::Scalar(255));
  f.known = cv::Mat::zeros(f.h, f.w, CV_8U);
  for (int y = 0; y < f.h; ++y) {
    uint8_t* row = free_mask.ptr<uint8_t>(y);
    uint8_t* known = f.known.ptr<uint8_t>(y);
    for (int x = 0; x < f.w; ++x) {
      const int8_t v = grid.value(x0 + x, y0 + y);
      known[x] = v != TiledGrid::kUnknown;
      if (known[x] && v > occupied_above) row[x] = 0, ++f.occupied;
    }
  }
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

// Candidates are stored angle-major, then ty, then tx: the same translation at the neighbouring angles is
// one block of side*side away. A parabola through the three scores gives the angle between the steps.
template <class C>
double subStepAngleImpl(const std::vector<C>& cands, const C& best, int side, double step) {
  const size_t block = static_cast<size_t>(side) * side;
  const size_t i = static_cast<size_t>(&best - cands.data());
  if (i < block || i + block >= cands.size()) return 0.0;
  const double a = cands[i - block].score, b = best.score, c = cands[i + block].score;
  const double denom = a - 2.0 * b + c;
  return denom < -1e-12 ? 0.5 * (a - c) / denom * step : 0.0;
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
  const int lin = static_cast<int>(std::lround(s_.linear_window / res_m));
  const int ang = static_cast<int>(std::lround(s_.angular_window / s_.angular_step));
  struct Candidate {
    double score, dx, dy, th;
  };
  std::vector<Candidate> cands;
  std::vector<int> ix(pts.size()), iy(pts.size());
  size_t known_points = 0;  // scores are means over the points that land where the map knows something
  for (const auto& p : pts) known_points += field.isKnown(grid.cellOf(p.x()), grid.cellOf(p.y()));
  if (static_cast<int>(known_points) < s_.min_points) return res.why = "too few scan points on mapped ground", res;
  for (int a = -ang; a <= ang; ++a) {
    const double th = a * s_.angular_step, c = std::cos(th), s = std::sin(th);
    for (size_t i = 0; i < pts.size(); ++i) {  // rotate about the sensor, then index
      const Eigen::Vector2d d = pts[i] - centre;
      ix[i] = grid.cellOf(centre.x() + c * d.x() - s * d.y());
      iy[i] = grid.cellOf(centre.y() + s * d.x() + c * d.y());
    }
    for (int ty = -lin; ty <= lin; ++ty) {
      for (int tx = -lin; tx <= lin; ++tx) {
        double sum = 0.0;
        for (size_t i = 0; i < pts.size(); ++i) sum += field.at(ix[i] + tx, iy[i] + ty);
        const double mean = sum / known_points;
        const double dev = std::hypot(tx * res_m, ty * res_m) / std::max(s_.linear_window, res_m) +
                           std::abs(th) / std::max(s_.angular_window, s_.angular_step);
        cands.push_back({mean - s_.prior_weight * dev, tx * res_m, ty * res_m, th});
      }
    }
  }
  const Candidate& best = *std::max_element(cands.begin(), cands.end(),
                                            [](const Candidate& a, const Candidate& b) { return a.score < b.score; });
  auto subStepAngle = [&](const std::vector<Candidate>& cs, const Candidate& b, int side) {
    return subStepAngleImpl(cs, b, side, s_.angular_step);
  };
  res.score = best.score;
  if (best.score < s_.min_score) return res.why = "best score below min_score", res;
  const double th = best.th + subStepAngle(cands, best, 2 * lin + 1);
  // Spread of near-best translations: large along a direction = that direction is not pinned down.
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  double wsum = 0.0;
  for (const auto& c : cands) {
    if (c.score < best.score - 0.02 || std::abs(c.th - best.th) > 1e-9) continue;
    const Eigen::Vector2d d(c.dx - best.dx, c.dy - best.dy);
    cov += d * d.transpose();
    wsum += 1.0;
  }
  cov /= std::max(1.0, wsum);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  Eigen::Vector2d t(best.dx, best.dy);
  Eigen::Vector2d kept = Eigen::Vector2d::Zero();
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector2d axis = eig.eigenvectors().col(k);
    if (std::sqrt(std::max(0.0, eig.eigenvalues()[k])) <= s_.ambiguity) kept += axis.dot(t) * axis;
  }
  res.pinned_x = res.pinned_y = true;
  for (int k = 0; k < 2; ++k) {
    if (std::sqrt(std::max(0.0, eig.eigenvalues()[k])) > s_.ambiguity) {
      const Eigen::Vector2d axis = eig.eigenvectors().col(k);
      if (std::abs(axis.x()) > 0.5) res.pinned_x = false;
      if (std::abs(axis.y()) > 0.5) res.pinned_y = false;
    }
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
