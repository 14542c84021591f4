#include "fleet_mapping/eval/merge_cases.h"

#include <cmath>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "fleet_mapping/common/map_file.h"
#include "fleet_mapping/common/pose_lift.h"
#include "fleet_mapping/merging/grid_image.h"

namespace fleet_mapping {
namespace eval {
namespace {

OccupancyGridData regrid(const OccupancyGridData& g, const Pose2D& P) {
  const double r = g.resolution;
  const Pose2D F_T_S = inverse(P);
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e18), hi = -lo;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d c = transformPoint(F_T_S, g.origin + r * Eigen::Vector2d(k & 1 ? g.width : 0, k & 2 ? g.height : 0));
    lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
  }
  OccupancyGridData out;
  out.resolution = r;
  out.origin = r * Eigen::Vector2d(std::floor(lo.x() / r), std::floor(lo.y() / r));
  out.width = static_cast<int>(std::ceil((hi.x() - out.origin.x()) / r)), out.height = static_cast<int>(std::ceil((hi.y() - out.origin.y()) / r));
  out.data.assign(static_cast<size_t>(out.width) * out.height, -1);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const Eigen::Vector2d s = (transformPoint(P, out.origin + r * Eigen::Vector2d(x + 0.5, y + 0.5)) - g.origin) / r;
      const int sx = static_cast<int>(std::floor(s.x())), sy = static_cast<int>(std::floor(s.y()));
      if (g.inside(sx, sy)) out.data[static_cast<size_t>(y) * out.width + x] = g.at(sx, sy);
    }
  return out;
}

// Where image b's pixels lie in image a when both are crops of one image: 64-px patches of b holding walls found
// in a by template matching (near-identical pixels only), each voting for an offset; the winner needs 4 votes and
// twice the runner-up's. a_pixel = b_pixel + offset.
bool identicalPixelOffset(const cv::Mat& a, const cv::Mat& b, cv::Point& offset) {
  std::map<std::pair<int, int>, int> votes;
  for (int py = 0; py + 64 <= b.rows; py += 32)
    for (int px = 0; px + 64 <= b.cols; px += 32) {
      const cv::Mat patch = b(cv::Rect(px, py, 64, 64));
      if (cv::countNonZero(patch < 100) < 150) continue;  // blank patches match anywhere
      cv::Mat r;
      cv::matchTemplate(a, patch, r, cv::TM_SQDIFF_NORMED);
      double best;
      cv::Point at;
      cv::minMaxLoc(r, &best, nullptr, &at, nullptr);
      if (best < 0.03) ++votes[{at.x - px, at.y - py}];
    }
  int first = 0, second = 0;
  for (const auto& v : votes)
    if (v.second > first) second = first, first = v.second, offset = {v.first.first, v.first.second};
    else second = std::max(second, v.second);
  return first >= 4 && first >= 2 * second;
}

// Truth of two image maps (origin 0, map_server rows: y up) that are crops of one image: b's frame in a's.
void setCropTruth(MergeCase& c, const std::string& path_a, const std::string& path_b) {
  const cv::Mat a = cv::imread(path_a, cv::IMREAD_GRAYSCALE), b = cv::imread(path_b, cv::IMREAD_GRAYSCALE);
  cv::Point d;
  if (a.empty() || b.empty() || !identicalPixelOffset(a, b, d)) return;
  const double r = c.a.resolution;
  c.has_truth = true;
  c.a_T_b = {d.x * r, (a.rows - b.rows - d.y) * r, 0.0};
}

}  // namespace

OccupancyGridData regridded(const OccupancyGridData& g, const Pose2D& P) { return regrid(g, P); }

MergeCase cropCase(const std::string& name, const OccupancyGridData& source, double overlap, double angle,
                   const Eigen::Vector2d& shift) {
  const OccupancyGridData known = merging::cropToKnown(source, 0);
  MergeCase c;
  c.name = name;
  c.has_truth = true;
  const bool along_x = known.width >= known.height;
  const int W = along_x ? known.width : known.height, crop = static_cast<int>(std::lround(W / (2.0 - overlap)));
  c.a = along_x ? cropGrid(known, 0, 0, crop, known.height) : cropGrid(known, 0, 0, known.width, crop);
  const OccupancyGridData b0 = along_x ? cropGrid(known, W - crop, 0, crop, known.height)
                                       : cropGrid(known, 0, W - crop, known.width, crop);
  // b's frame: rotated by angle about b0's centre, then shifted (S_T_b).
  const Eigen::Vector2d centre = b0.origin + 0.5 * b0.resolution * Eigen::Vector2d(b0.width, b0.height);
  const double cs = std::cos(angle), sn = std::sin(angle);
  const Eigen::Vector2d t = centre - Eigen::Vector2d(cs * centre.x() - sn * centre.y(), sn * centre.x() + cs * centre.y()) + shift;
  c.a_T_b = {t.x(), t.y(), angle};
  c.b = regrid(b0, c.a_T_b);
  return c;
}

OccupancyGridData loadImageMap(const std::string& path, double resolution) {
  MapImageRules rules;
  rules.resolution = resolution;
  rules.free_thresh = 0.05;
  return loadMapImage(path, rules);
}

std::vector<MergeCase> realPairs(const std::string& dir, const std::string& only) {
  std::vector<MergeCase> out;
  auto exists = [](const std::string& p) { return std::ifstream(p).good(); };
  auto wanted = [&](const std::string& name) { return only.empty() || name == only; };
  auto yamlPair = [&](const std::string& name, const std::string& a, const std::string& b) {
    if (wanted(name) && exists(dir + a) && exists(dir + b)) out.push_back({name, loadMapFile(dir + a), loadMapFile(dir + b), false, {}});
  };
  auto imagePair = [&](const std::string& name, const std::string& a, const std::string& b, double res) {
    if (!wanted(name) || !exists(dir + a) || !exists(dir + b)) return;
    out.push_back({name, loadImageMap(dir + a, res), loadImageMap(dir + b, res), false, {}});
    if (name.rfind("radish/", 0) == 0) setCropTruth(out.back(), dir + a, dir + b);  // crops of one image
  };
  yamlPair("olin_ac109", "olin_ac109/ac109_1.yaml", "olin_ac109/ac109_2.yaml");
  imagePair("level5", "level5/level5_hokuyo.jpg", "level5/level5_vel.jpg", 0.05);
  const std::string r = "radish_crops/";
  for (const char* base : {"Andrew_Howard_SDR_site_crop_", "ap_hill_crop_", "csc_crop_", "intel_oregon_crop_"})
    imagePair(std::string("radish/") + base + "1_2", r + base + "1.jpg", r + base + "2.jpg", 0.05);
  imagePair("radish/fr097_crop1_2", r + "fr097_crop1.jpg", r + "fr097_crop2.jpg", 0.05);
  for (int k = 1; k < 5; ++k)
    imagePair("radish/fr079_freeform_crop" + std::to_string(k) + "_" + std::to_string(k + 1),
              r + "fr079_freeform_crop" + std::to_string(k) + ".jpg", r + "fr079_freeform_crop" + std::to_string(k + 1) + ".jpg", 0.05);
  for (int k = 1; k < 4; ++k)
    imagePair("radish/fr097_multi_crop" + std::to_string(k) + "_" + std::to_string(k + 1),
              r + "fr097_multi_crop" + std::to_string(k) + ".jpg", r + "fr097_multi_crop" + std::to_string(k + 1) + ".jpg", 0.05);
  return out;
}

void poseError(const MergeCase& c, const Pose2D& e, double& rotation, double& translation) {
  rotation = std::abs(wrapAngle(e.yaw - c.a_T_b.yaw));
  const Eigen::Vector2d centre = c.b.origin + 0.5 * c.b.resolution * Eigen::Vector2d(c.b.width, c.b.height);
  translation = (transformPoint(e, centre) - transformPoint(c.a_T_b, centre)).norm();
}

}  // namespace eval
}  // namespace fleet_mapping
