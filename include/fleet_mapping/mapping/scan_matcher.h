#pragma once
// Correlative scan matching of a band scan against the map built so far: an exhaustive search over a small
// window of rotations (about the sensor) and translations around the odometry prediction, scored on a
// distance field of the map's occupied cells, with a prior that prefers odometry. Branch and bound over blocks
// of translations finds the exhaustive search's best without scoring most candidates. A match is applied only
// along the directions it pins down: a 57 deg view of one corridor wall corrects across the wall, not along.
#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "fleet_mapping/common/pose2d.h"
#include "fleet_mapping/mapping/tiled_grid.h"

namespace fleet_mapping {
namespace mapping {

struct MatcherSettings {
  bool enabled = true;
  double linear_window = 0.08;    // m, each way
  double angular_window = 2.0 * M_PI / 180.0;  // rad, each way
  double angular_step = 0.1 * M_PI / 180.0;
  double sigma = 0.015;           // m: width of the score around an occupied cell
  double min_score = 0.35;        // mean point score (0..1) below which the match is refused
  int min_points = 30;            // fewer scan points: no match
  int max_points = 400;           // the scan is subsampled to at most this
  double prior_weight = 0.05;     // score lost per window of deviation from odometry (keeps it when flat)
  double ambiguity = 0.02;        // m: spread of near-best candidates above which a direction is unpinned
  int min_map_cells = 50;         // occupied cells needed near the scan before matching
  double max_range = 6.0;         // scan points this far are matched (noisier than the 4 m that is mapped)
  int search_block = 16;          // cells: branch and bound over blocks of this side, then a quarter of it, ...; 1 = exhaustive
  // false: a candidate's score is its sum over the points that land on known ground at the prediction (the live
  // map's edge says nothing); true: over every point, so a shift cannot score more by moving points onto the map
  // (a loop search's wide window against a submap).
  bool score_over_all_points = false;
  void validate() const;
};

struct MatchResult {
  bool ok = false;
  double score = 0.0;           // mean point score of the best candidate
  Pose2D correction;            // applied to map points: p' = R p + t (map frame)
  bool pinned_x = false, pinned_y = false;  // along the map axes after the ambiguity test
  std::string why;              // when !ok
};

class ScanMatcher {
 public:
  explicit ScanMatcher(const MatcherSettings& s);
  // points: scan endpoints in the map frame as predicted by odometry; centre: the sensor position.
  MatchResult match(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& centre, const TiledGrid& grid,
                    int occupied_above) const;

 private:
  MatcherSettings s_;
};

}  // namespace mapping
}  // namespace fleet_mapping
