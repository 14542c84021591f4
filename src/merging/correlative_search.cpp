#include "fleet_mapping/merging/correlative_search.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/merging/grid_image.h"

namespace fleet_mapping {
namespace merging {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Any nonzero cell of a factor x factor block -> 255 (the mask padded to whole blocks).
cv::Mat anyPooled(const cv::Mat& mask, int factor) {
  if (factor == 1) return mask.clone();
  cv::Mat padded, out;
  const int w = (mask.cols + factor - 1) / factor, h = (mask.rows + factor - 1) / factor;
  cv::copyMakeBorder(mask, padded, 0, h * factor - mask.rows, 0, w * factor - mask.cols, cv::BORDER_CONSTANT, 0);
  cv::resize(padded, out, cv::Size(w, h), 0, 0, cv::INTER_AREA);
  return out > 0;
}

// What j's walls are scored on: 1 on i's walls, falling to 0 at two cells, -penalty in open space beyond.
cv::Mat agreementField(const cv::Mat& walls, const cv::Mat& known, double penalty) {
  cv::Mat dist;
  cv::distanceTransform(~walls, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::Mat field(walls.size(), CV_32F);
  for (int y = 0; y < walls.rows; ++y)
    for (int x = 0; x < walls.cols; ++x) {
      const float d = dist.at<float>(y, x);
      field.at<float>(y, x) = d < 2.0f ? 1.0f - 0.5f * d : known.at<uint8_t>(y, x) ? static_cast<float>(-penalty) : 0.0f;
    }
  return field;
}

std::vector<cv::Point2f> wallPoints(const cv::Mat& walls) {
  std::vector<cv::Point> px;
  cv::findNonZero(walls, px);
  std::vector<cv::Point2f> out;
  for (const cv::Point& p : px) out.emplace_back(p.x + 0.5f, p.y + 0.5f);  // continuous: cell centres
  return out;
}

// The circular cross-correlation's strongest local maxima (degrees), at least 5 deg apart.
std::vector<int> rotationPeaks(const std::vector<double>& hi, const std::vector<double>& hj, int count) {
  std::vector<double> c(180, 0.0);
  for (int k = 0; k < 180; ++k)
    for (int b = 0; b < 180; ++b) c[k] += hi[(b + k) % 180] * hj[b];
  std::vector<int> order(180);
  for (int k = 0; k < 180; ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return c[a] > c[b]; });
  std::vector<int> peaks;
  for (int k : order) {
    const bool local = c[k] >= c[(k + 1) % 180] && c[k] >= c[(k + 179) % 180];
    const bool apart = std::none_of(peaks.begin(), peaks.end(), [&](int p) { return std::min(std::abs(p - k), 180 - std::abs(p - k)) < 5; });
    if (local && apart) peaks.push_back(k);
    if (static_cast<int>(peaks.size()) == count) break;
  }
  return peaks;
}

struct Coarse {
  cv::Mat walls, known;
};

Coarse coarseOf(const cv::Mat& cells, int factor, int occupied_threshold) {
  const cv::Mat known = cells != kUnknownCell, walls = known & (cells >= occupied_threshold);
  return {anyPooled(walls, factor), anyPooled(known, factor)};
}

// The best two translations of j's walls rotated by theta (coarse cells, continuous): q_i = R q_j + t.
void bestTranslations(const cv::Mat& field, const std::vector<cv::Point2f>& pts, double theta,
                      std::vector<SearchHypothesis>& out) {
  const double c = std::cos(theta), s = std::sin(theta);
  std::vector<cv::Point2f> r(pts.size());
  float mx = 1e9f, my = 1e9f, Mx = -1e9f, My = -1e9f;
  for (size_t k = 0; k < pts.size(); ++k) {
    r[k] = {static_cast<float>(c * pts[k].x - s * pts[k].y), static_cast<float>(s * pts[k].x + c * pts[k].y)};
    mx = std::min(mx, r[k].x), my = std::min(my, r[k].y), Mx = std::max(Mx, r[k].x), My = std::max(My, r[k].y);
  }
  const int bw = static_cast<int>(std::floor(Mx - mx)) + 1, bh = static_cast<int>(std::floor(My - my)) + 1;
  cv::Mat tpl = cv::Mat::zeros(bh, bw, CV_32F);
  for (const auto& p : r) tpl.at<float>(static_cast<int>(p.y - my), static_cast<int>(p.x - mx)) += 1.0f;
  cv::Mat padded, score;
  cv::copyMakeBorder(field, padded, bh, bh, bw, bw, cv::BORDER_CONSTANT, 0);
  cv::matchTemplate(padded, tpl, score, cv::TM_CCORR);
  for (int pass = 0; pass < 2; ++pass) {
    double best;
    cv::Point at;
    cv::minMaxLoc(score, nullptr, &best, nullptr, &at);
    // Template cell x holds rotated points in [x + mx, x + mx + 1); at offset u it lies on field cell u + x - bw.
    SearchHypothesis h;
    h.j_to_i = cv::Matx23d(c, -s, at.x - bw - mx, s, c, at.y - bh - my);
    h.score = best / static_cast<double>(pts.size());
    out.push_back(h);
    cv::rectangle(score, cv::Rect(at.x - 3, at.y - 3, 7, 7), cv::Scalar(-1e30), cv::FILLED);
  }
}

// Keeps the best, distinct by more than 3 deg or 3 cells.
std::vector<SearchHypothesis> distinctBest(std::vector<SearchHypothesis> all, int count) {
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  std::vector<SearchHypothesis> kept;
  for (const auto& h : all) {
    const bool repeat = std::any_of(kept.begin(), kept.end(), [&](const SearchHypothesis& k) {
      const double dyaw = std::remainder(std::atan2(h.j_to_i(1, 0), h.j_to_i(0, 0)) - std::atan2(k.j_to_i(1, 0), k.j_to_i(0, 0)), 2 * M_PI);
      return std::abs(dyaw) <= 3.0 * kDeg && std::hypot(h.j_to_i(0, 2) - k.j_to_i(0, 2), h.j_to_i(1, 2) - k.j_to_i(1, 2)) <= 3.0;
    });
    if (!repeat) kept.push_back(h);
    if (static_cast<int>(kept.size()) == count) break;
  }
  return kept;
}

// A transform between coarse continuous coordinates -> between the full grids' pixels (centres at integers).
cv::Matx23d toPixels(const cv::Matx23d& T, int factor) {
  const double f = factor, c = T(0, 0), s = T(1, 0);
  // X = q + 0.5 (continuous), X_i = R X_j + f t  =>  q_i = R q_j + R (0.5, 0.5) - (0.5, 0.5) + f t
  return {c, -s, f * T(0, 2) + 0.5 * (c - s) - 0.5, s, c, f * T(1, 2) + 0.5 * (s + c) - 0.5};
}

}  // namespace

void SearchSettings::validate() const {
  require(std::isfinite(cell) && cell > 0.0, "search cell", "must be > 0 m");
  require(max_side >= 16, "search max_side", "must be >= 16 cells");
  require(rotation_peaks >= 1 && rotation_peaks <= 30, "search rotation_peaks", "must be in [1, 30]");
  require(rotation_spread_deg >= 0.0 && rotation_spread_deg <= 10.0, "search rotation_spread_deg", "must be in [0, 10]");
  require(hypotheses >= 1, "search hypotheses", "must be >= 1");
  require(open_penalty >= 0.0, "search open_penalty", "must be >= 0");
}

std::vector<double> orientationSpectrum(const cv::Mat& walls) {
  cv::Mat f, gx, gy;
  walls.convertTo(f, CV_32F, 1.0 / 255.0);
  cv::GaussianBlur(f, f, cv::Size(5, 5), 1.0);
  cv::Sobel(f, gx, CV_32F, 1, 0, 3);
  cv::Sobel(f, gy, CV_32F, 0, 1, 3);
  std::vector<double> h(180, 0.0);
  for (int y = 0; y < f.rows; ++y)
    for (int x = 0; x < f.cols; ++x) {
      const double a = gx.at<float>(y, x), b = gy.at<float>(y, x), m = std::hypot(a, b);
      if (m < 1e-3) continue;
      const int bin = static_cast<int>(std::floor(std::fmod(std::atan2(b, a) / kDeg + 360.0, 180.0))) % 180;
      h[bin] += m;
    }
  return h;
}

std::vector<SearchHypothesis> correlativeSearch(const cv::Mat& cells_i, const cv::Mat& cells_j, double metres_per_cell,
                                                const SearchSettings& s) {
  s.validate();
  const int side = std::max({cells_i.cols, cells_i.rows, cells_j.cols, cells_j.rows});
  const int factor = std::max({1, static_cast<int>(std::lround(s.cell / metres_per_cell)), (side + s.max_side - 1) / s.max_side});
  const Coarse ci = coarseOf(cells_i, factor, s.occupied_threshold), cj = coarseOf(cells_j, factor, s.occupied_threshold);
  const std::vector<cv::Point2f> pts = wallPoints(cj.walls);
  if (pts.empty() || cv::countNonZero(ci.walls) == 0) return {};
  const cv::Mat field = agreementField(ci.walls, ci.known, s.open_penalty);
  std::vector<SearchHypothesis> all;
  const int spread = static_cast<int>(std::floor(s.rotation_spread_deg));
  for (int peak : rotationPeaks(orientationSpectrum(ci.walls), orientationSpectrum(cj.walls), s.rotation_peaks))
    for (int half : {0, 180})
      for (int d = -spread; d <= spread; ++d) bestTranslations(field, pts, (peak + half + d) * kDeg, all);
  std::vector<SearchHypothesis> best = distinctBest(all, s.hypotheses);
  for (auto& h : best) h.j_to_i = toPixels(h.j_to_i, factor);
  return best;
}

}  // namespace merging
}  // namespace fleet_mapping
