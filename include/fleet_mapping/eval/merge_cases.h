#pragma once
// Merging cases with ground truth: two overlapping crops of one real map, the second rotated and moved,
// and the real map pairs in ../shared/data/maps (read with map_server's rules).
#include <string>
#include <vector>

#include "fleet_mapping/common/occupancy_grid.h"
#include "fleet_mapping/common/pose2d.h"

namespace fleet_mapping {
namespace eval {

struct MergeCase {
  std::string name;
  OccupancyGridData a, b;
  bool has_truth = false;
  Pose2D a_T_b;  // b's frame in a's frame (the truth), metres
};

// Grid g (in frame S) re-gridded in frame F, with S_T_F = P: a canvas holding all of it, origin at F's zero.
OccupancyGridData regridded(const OccupancyGridData& g, const Pose2D& P);

// Splits the known area of `source` along its longer side into two crops sharing `overlap` of each crop's
// area, then re-grids the second in a frame rotated by angle (rad) about its centre and moved by `shift` (m).
MergeCase cropCase(const std::string& name, const OccupancyGridData& source, double overlap, double angle,
                   const Eigen::Vector2d& shift = Eigen::Vector2d(3.0, -2.0));

// The real pairs under maps_dir; missing files are skipped. The radish pairs are crops of one image: their truth
// is the offset at which b's pixels are a's (found by template matching), when one is found. With `only`, just
// the pair of that name.
std::vector<MergeCase> realPairs(const std::string& maps_dir, const std::string& only = "");  // only: that one

// Image maps without a yaml: map_server's rules with free_thresh 0.05, because their unknown grey is 205,
// 229 or 127 with JPEG smear (map_server's 0.196 would call 205 free).
OccupancyGridData loadImageMap(const std::string& path, double resolution);

// Pose error of an estimate: rotation (rad) and the distance (m) by which the estimate misplaces b's centre.
void poseError(const MergeCase& c, const Pose2D& estimate, double& rotation, double& translation);

}  // namespace eval
}  // namespace fleet_mapping
