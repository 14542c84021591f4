#include "fleet_mapping/eval/map_rotation.h"

#include <algorithm>
#include <cmath>

#include "fleet_mapping/merging/grid_image.h"
#include "fleet_mapping/merging/wall_agreement.h"

namespace fleet_mapping {
namespace eval {

double mapRotationAgainst(const OccupancyGridData& map, const OccupancyGridData& truth, double resolution) {
  const OccupancyGridData t = merging::resampled(truth, resolution);
  const int factor = std::max(1, static_cast<int>(std::lround(resolution / map.resolution)));
  OccupancyGridData m = merging::maxPooled(merging::cropToKnown(map, factor * 4), factor);  // walls kept
  m = merging::resampled(m, resolution);
  // Pixels of the map -> pixels of the truth where the frames agree: a shift by the origins' difference.
  const Eigen::Vector2d shift = (m.origin - t.origin) / resolution;
  const cv::Matx23d identity(1, 0, shift.x(), 0, 1, shift.y());
  const cv::Matx23d refined = merging::refineAlignment(merging::cellImage(t), merging::cellImage(m), identity, 50, 1.0 / 64);  // 1/64 deg
  return -std::atan2(refined(1, 0), refined(0, 0));  // the refinement turns the map back onto the truth
}

}  // namespace eval
}  // namespace fleet_mapping
