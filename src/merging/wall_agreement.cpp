#include "fleet_mapping/merging/wall_agreement.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "fleet_mapping/merging/grid_image.h"

namespace fleet_mapping {
namespace merging {
namespace {

// Cells within radius of a nonzero cell of mask.
cv::Mat dilatedBy(const cv::Mat& mask, int radius) {
  cv::Mat out;
  const int k = 2 * radius + 1;
  cv::dilate(mask, out, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k)));
  return out;
}

cv::Mat wallMask(const cv::Mat& cells, int occupied_threshold) {
  return (cells >= occupied_threshold) & (cells != kUnknownCell);
}

// Walls a sensor saw: within surface_cells of a known free cell (all walls when 0).
cv::Mat seenWalls(const cv::Mat& cells, const AgreementRule& r) {
  const cv::Mat walls = wallMask(cells, r.occupied_threshold);
  if (r.surface_cells <= 0) return walls;
  return walls & dilatedBy(cells < r.occupied_threshold, r.surface_cells);
}

// Mean distance (capped at 5 cells, bilinear) from the moved walls (pixels of moved) to the fixed walls, over the
// walls that landed on fixed known cells when the set was chosen (a changing set would reward leaving the overlap).
struct Chamfer {
  static constexpr double kCap = 5.0;
  cv::Mat dist, known;
  std::vector<cv::Point2d> all, walls;
  bool onKnown(const cv::Point2d& q) const {
    const int x = static_cast<int>(std::lround(q.x)), y = static_cast<int>(std::lround(q.y));
    return x >= 0 && y >= 0 && x < known.cols && y < known.rows && known.at<uint8_t>(y, x);
  }
  void choose(const cv::Matx23d& T) {
    walls.clear();
    for (const auto& p : all)
      if (onKnown(applied(T, p))) walls.push_back(p);
  }
  double at(double x, double y) const {
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    if (x0 < 0 || y0 < 0 || x0 + 1 >= dist.cols || y0 + 1 >= dist.rows) return kCap;
    const double fx = x - x0, fy = y - y0;
    const double d = (1 - fy) * ((1 - fx) * dist.at<float>(y0, x0) + fx * dist.at<float>(y0, x0 + 1)) +
                     fy * ((1 - fx) * dist.at<float>(y0 + 1, x0) + fx * dist.at<float>(y0 + 1, x0 + 1));
    return std::min(kCap, d);
  }
  double operator()(const cv::Matx23d& T) const {
    double sum = 0.0;
    for (const cv::Point2d& p : walls) {
      const cv::Point2d q = applied(T, p);
      sum += at(q.x, q.y);
    }
    return walls.empty() ? kCap : sum / static_cast<double>(walls.size());
  }
};

// T after rotating by dyaw about c (fixed pixels) and shifting by (dx, dy).
cv::Matx23d nudged(const cv::Matx23d& T, double dyaw, double dx, double dy, const cv::Point2d& c) {
  const double cs = std::cos(dyaw), sn = std::sin(dyaw);
  const cv::Matx33d R(cs, -sn, c.x - cs * c.x + sn * c.y + dx, sn, cs, c.y - sn * c.x - cs * c.y + dy, 0, 0, 1);
  const cv::Matx33d M = R * cv::Matx33d(T(0, 0), T(0, 1), T(0, 2), T(1, 0), T(1, 1), T(1, 2), 0, 0, 1);
  return {M(0, 0), M(0, 1), M(0, 2), M(1, 0), M(1, 1), M(1, 2)};
}

// The smaller eigenvalue of the scatter of wall normals at cells: each cell's local structure tensor (gradients of
// the blurred mask, smoothed: a one-cell wall has no gradient on its centre line, but both flanks' squares add up)
// scaled to unit trace, so each wall cell counts once, summed.
double weakestNormalSpread(const cv::Mat& walls, const cv::Mat& cells) {
  cv::Mat f, gx, gy;
  walls.convertTo(f, CV_32F, 1.0 / 255.0);
  cv::GaussianBlur(f, f, cv::Size(5, 5), 1.0);
  cv::Sobel(f, gx, CV_32F, 1, 0, 3);
  cv::Sobel(f, gy, CV_32F, 0, 1, 3);
  cv::Mat jxx = gx.mul(gx), jxy = gx.mul(gy), jyy = gy.mul(gy);
  for (cv::Mat* m : {&jxx, &jxy, &jyy}) cv::GaussianBlur(*m, *m, cv::Size(7, 7), 1.5);
  std::vector<cv::Point> at;
  cv::findNonZero(cells, at);
  double xx = 0.0, xy = 0.0, yy = 0.0;
  for (const cv::Point& p : at) {
    const double a = jxx.at<float>(p), b = jxy.at<float>(p), c = jyy.at<float>(p), t = a + c;
    if (t < 1e-9) continue;
    xx += a / t, xy += b / t, yy += c / t;
  }
  const double tr = xx + yy, det = xx * yy - xy * xy;
  return 0.5 * tr - std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
}

}  // namespace

WallView wallView(const cv::Mat& cells, const AgreementRule& r) {
  WallView v;
  v.cells = cells;
  v.walls = seenWalls(cells, r);
  cv::distanceTransform(~v.walls, v.dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);  // in cells
  return v;
}

Agreement agreementOf(const WallView& fixed, const cv::Mat& moved, const cv::Matx23d& moved_to_fixed, const AgreementRule& r) {
  cv::Mat warped;
  cv::warpAffine(moved, warped, cv::Mat(moved_to_fixed), fixed.cells.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT,
                 cv::Scalar(kUnknownCell));
  const cv::Mat moved_walls = seenWalls(warped, r);
  const cv::Mat on_known = moved_walls & (fixed.cells != kUnknownCell), near = fixed.dist <= r.margin_cells;
  cv::Mat open = on_known & ~near, judged = on_known.clone();
  if (r.evidence_cells > 0) open &= fixed.dist <= r.evidence_cells, judged &= fixed.dist <= r.evidence_cells;
  Agreement a;
  if (r.measure_across) a.across = weakestNormalSpread(moved_walls, on_known & near);
  a.walls = cv::countNonZero(moved_walls);
  a.overlap = cv::countNonZero(on_known);
  a.judged = cv::countNonZero(judged);
  a.hits = cv::countNonZero(on_known & near);
  a.conflicts = cv::countNonZero(open);
  return a;
}

MutualAgreement mutualAgreement(const WallView& i, const WallView& j, const cv::Matx23d& j_to_i, const AgreementRule& r) {
  cv::Matx23d inv;
  cv::invertAffineTransform(j_to_i, inv);
  return {agreementOf(i, j.cells, j_to_i, r), agreementOf(j, i.cells, inv, r)};
}

AlignmentRefiner::AlignmentRefiner(const cv::Mat& fixed, const cv::Mat& moved, int occupied_threshold) {
  cv::distanceTransform(~wallMask(fixed, occupied_threshold), dist_, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  known_ = fixed != kUnknownCell;
  std::vector<cv::Point> px;
  cv::findNonZero(wallMask(moved, occupied_threshold), px);
  const size_t stride = px.size() / 4000 + 1;  // a few thousand walls measure it as well as all
  for (size_t k = 0; k < px.size(); k += stride) moved_walls_.emplace_back(px[k].x, px[k].y);
}

cv::Matx23d AlignmentRefiner::refine(const cv::Matx23d& moved_to_fixed, double finest_step) const {
  Chamfer f;
  f.dist = dist_, f.known = known_, f.all = moved_walls_;
  cv::Point2d c(0, 0);
  f.choose(moved_to_fixed);
  if (f.walls.empty()) return moved_to_fixed;
  for (const auto& p : f.walls) c += applied(moved_to_fixed, p);
  c *= 1.0 / static_cast<double>(f.walls.size());
  cv::Matx23d best = moved_to_fixed;
  double score = 0.0;
  // The best of the 27 neighbours (rotation x shift x shift by -step, 0, +step) until none is better, then half the step.
  for (double step = 1.0; step >= finest_step * 0.999; step *= 0.5) {
    f.choose(best);
    score = f(best);
    for (int rounds = 0; rounds < 20; ++rounds) {
      cv::Matx23d next = best;
      for (int k = 0; k < 27; ++k) {
        const double dyaw = (k % 3 - 1) * step * M_PI / 180.0, dx = (k / 3 % 3 - 1) * step, dy = (k / 9 - 1) * step;
        const cv::Matx23d T = nudged(best, dyaw, dx, dy, c);
        const double v = f(T);
        if (v < score - 1e-9) score = v, next = T;
      }
      if (next == best) break;
      best = next;
    }
  }
  return best;
}

}  // namespace merging
}  // namespace fleet_mapping
