#include "fleet_mapping/merging/pair_estimator.h"

#include <cmath>
#include <cstdio>
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "fleet_mapping/merging/grid_image.h"
#include "fleet_mapping/merging/wall_agreement.h"

namespace fleet_mapping {
namespace merging {
namespace {

std::string format(const char* fmt, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

// Matches j -> i passing the ratio test: the point pairs, j's first.
void ratioMatches(const GridFeatures& i, const GridFeatures& j, double ratio, std::vector<cv::Point2f>& pj,
                  std::vector<cv::Point2f>& pi) {
  if (i.descriptors.rows < 2 || j.descriptors.rows < 2) return;
  std::vector<std::vector<cv::DMatch>> knn;
  cv::BFMatcher(cv::NORM_HAMMING).knnMatch(j.descriptors, i.descriptors, knn, 2);
  for (const auto& m : knn)
    if (m.size() == 2 && m[0].distance < ratio * m[1].distance)
      pj.push_back(j.keypoints[m[0].queryIdx].pt), pi.push_back(i.keypoints[m[0].trainIdx].pt);
}

// Indices of the pairs within threshold of the transform.
std::vector<int> inliersOf(const cv::Matx23d& T, const std::vector<cv::Point2f>& src,
                           const std::vector<cv::Point2f>& dst, double threshold) {
  std::vector<int> in;
  for (size_t k = 0; k < src.size(); ++k) {
    const double x = T(0, 0) * src[k].x + T(0, 1) * src[k].y + T(0, 2) - dst[k].x;
    const double y = T(1, 0) * src[k].x + T(1, 1) * src[k].y + T(1, 2) - dst[k].y;
    if (x * x + y * y <= threshold * threshold) in.push_back(static_cast<int>(k));
  }
  return in;
}

// Rigid refit on the inliers, twice (the second on the rigid transform's own inliers).
cv::Matx23d refineRigid(cv::Matx23d T, const std::vector<cv::Point2f>& src, const std::vector<cv::Point2f>& dst,
                        double threshold, int& inliers) {
  for (int pass = 0; pass < 2; ++pass) {
    const std::vector<int> in = inliersOf(T, src, dst, threshold);
    inliers = static_cast<int>(in.size());
    if (in.size() < 2) return T;
    std::vector<cv::Point2f> s, d;
    for (int k : in) s.push_back(src[k]), d.push_back(dst[k]);
    T = fitRigid(s, d);
  }
  inliers = static_cast<int>(inliersOf(T, src, dst, threshold).size());
  return T;
}

}  // namespace

GridFeatures detectFeatures(const cv::Mat& cells, const MergeSettings& s) {
  GridFeatures f;
  f.cells = cells;
  cv::Ptr<cv::ORB> orb = cv::ORB::create(s.orb_features, 1.2f, s.orb_levels);
  orb->detectAndCompute(featureImage(cells, s.occupied_threshold), cv::noArray(), f.keypoints, f.descriptors);
  return f;
}

cv::Matx23d fitRigid(const std::vector<cv::Point2f>& src, const std::vector<cv::Point2f>& dst) {
  cv::Point2d cs(0, 0), cd(0, 0);
  for (size_t k = 0; k < src.size(); ++k) cs += cv::Point2d(src[k]), cd += cv::Point2d(dst[k]);
  cs /= static_cast<double>(src.size()), cd /= static_cast<double>(src.size());
  double dot = 0.0, cross = 0.0;
  for (size_t k = 0; k < src.size(); ++k) {
    const cv::Point2d a = cv::Point2d(src[k]) - cs, b = cv::Point2d(dst[k]) - cd;
    dot += a.x * b.x + a.y * b.y, cross += a.x * b.y - a.y * b.x;
  }
  const double yaw = std::atan2(cross, dot), c = std::cos(yaw), s = std::sin(yaw);
  return {c, -s, cd.x - (c * cs.x - s * cs.y), s, c, cd.y - (s * cs.x + c * cs.y)};
}

PairEstimate estimatePair(const GridFeatures& i, const GridFeatures& j, const MergeSettings& s, int margin_cells,
                          int evidence_cells) {
  PairEstimate e;
  std::vector<cv::Point2f> pj, pi;
  ratioMatches(i, j, s.match_ratio, pj, pi);
  e.matches = static_cast<int>(pj.size());
  if (e.matches < s.min_inliers) return e.reason = "too few feature matches (" + std::to_string(e.matches) + ")", e;
  cv::Mat inlier_mask;
  const cv::Mat A = cv::estimateAffinePartial2D(pj, pi, inlier_mask, cv::RANSAC, s.ransac_threshold,
                                                static_cast<size_t>(s.ransac_iterations), 0.995, 10);
  if (A.empty()) return e.reason = "no transform fits the matches", e;
  e.scale = std::hypot(A.at<double>(0, 0), A.at<double>(1, 0));
  const bool scaled = s.max_scale_estimate > 0.0 && std::abs(e.scale - 1.0) > s.max_scale_error;
  if (!std::isfinite(e.scale) || std::abs(e.scale - 1.0) > std::max(s.max_scale_error, s.max_scale_estimate))
    return e.reason = format(s.max_scale_estimate > 0.0 ? "scale %.3f: beyond the estimated scale's bound"
                                                       : "scale %.3f: grids of one resolution differ by rotation and translation only",
                             e.scale), e;
  e.scaled = scaled;
  if (scaled) {  // the similarity fit stands (its scale is j's resolution over i's)
    e.j_to_i = cv::Matx23d(A);
    e.inliers = static_cast<int>(inliersOf(e.j_to_i, pj, pi, s.ransac_threshold).size());
  } else {
    e.j_to_i = refineRigid(cv::Matx23d(A), pj, pi, s.ransac_threshold, e.inliers);
  }
  e.confidence = e.inliers / (8.0 + 0.3 * e.matches);
  const bool weak = e.confidence < s.confidence_threshold;
  if (e.inliers < s.min_inliers || e.confidence < s.weak_confidence)
    return e.reason = format("confidence %.2f (%.0f inliers) below the threshold", e.confidence, e.inliers), e;
  const MutualAgreement a = mutualAgreement(i.cells, j.cells, e.j_to_i, {s.occupied_threshold, margin_cells, evidence_cells, 0});
  e.overlap_walls = a.overlap();
  e.conflict = a.conflictShare();
  if (e.overlap_walls < (weak ? 4 : 1) * s.min_overlap_walls)
    return e.reason = format("only %.0f wall cells overlap: too little to confirm the match", e.overlap_walls), e;
  if (e.conflict > (weak ? s.weak_max_conflict : s.max_conflict))
    return e.reason = weak ? format("confidence %.2f below the threshold and %.0f %% of the walls land in the other "
                                    "grid's open space (a weak match needs the walls to agree)", e.confidence, 100.0 * e.conflict)
                           : format("%.0f %% of the walls land in the other grid's open space", 100.0 * e.conflict), e;
  e.ok = true;
  e.reason = "ok";
  return e;
}

}  // namespace merging
}  // namespace fleet_mapping
