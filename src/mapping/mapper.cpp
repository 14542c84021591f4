#include "fleet_mapping/mapping/mapper.h"

#include <cmath>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace mapping {

int occupiedSteps(const MapperSettings& s) {
  return static_cast<int>(std::lround(std::log(s.occupied_threshold / (1 - s.occupied_threshold)) * TiledGrid::kScale));
}

Mapper::Mapper(const MapperSettings& mapping, const MatcherSettings& matching)
    : s_(mapping), grid_(mapping.resolution), inserter_(mapping), matcher_(matching), m_(matching) {}

InsertReport Mapper::insert(const PointView& cloud, const Eigen::Isometry3d& odom_T_sensor) {
  InsertReport r;
  if (!odom_T_sensor.matrix().allFinite()) return r.why = "sensor pose is not finite", r;
  const BandScan in_odom = buildBandScan(cloud, odom_T_sensor, s_);
  if (in_odom.obstacle_points + in_odom.floor_points == 0)
    return r.why = "no valid points in the band (" + std::to_string(in_odom.invalid_points) + " invalid)", r;
  BandScan scan = in_odom.transformed(map_T_odom_.x, map_T_odom_.y, map_T_odom_.yaw);
  // Match against what is already mapped, before this scan touches the grid.
  if (m_.enabled && inserted_ > 0) {
    const ScanMatcher& matcher = recovery_ ? *recovery_ : matcher_;
    r.match = matcher.match(scan.hitPoints(m_.max_range), scan.origin, grid_, occupiedSteps(s_));
    if (r.match.ok) {
      const Pose2D& c = r.match.correction;
      map_T_odom_ = compose(c, map_T_odom_);
      scan = scan.transformed(c.x, c.y, c.yaw);
    } else if (recovery_) {
      return r.why = "not matched while recovering: " + r.match.why, r;
    }
  }
  r.cells_updated = inserter_.insert(scan, grid_);
  r.inserted = true;
  last_scan_ = std::move(scan);
  ++inserted_;
  return r;
}

void Mapper::setRecovery(const std::optional<MatcherSettings>& wide) {
  recovery_ = wide ? std::make_unique<ScanMatcher>(*wide) : nullptr;
}

void Mapper::insertScan(const BandScan& map_frame_scan) {
  inserter_.insert(map_frame_scan, grid_);
  last_scan_ = map_frame_scan;
  ++inserted_;
}

void Mapper::rebuild(const std::vector<BandScan>& map_frame_scans) {
  grid_.clear();
  inserted_ = 0;
  for (const BandScan& b : map_frame_scans) insertScan(b);
}

OccupancyGridData Mapper::occupancy(const CellBox* canvas) const {
  return grid_.toOccupancy(s_.free_threshold, s_.occupied_threshold, canvas);
}

void Mapper::loadMap(const OccupancyGridData& map) {
  require(std::abs(map.resolution - s_.resolution) < 1e-9, "map.resolution",
          "saved map has " + std::to_string(map.resolution) + " m cells, the mapper " + std::to_string(s_.resolution));
  require(map.data.size() == static_cast<size_t>(map.width) * map.height, "map.data", "size is not width * height");
  auto steps = [](double l) { return static_cast<int>(std::lround(l * TiledGrid::kScale)); };
  grid_.fromOccupancy(map, steps(s_.log_odds_min), steps(s_.log_odds_max));
  inserted_ = grid_.tileCount() > 0 ? 1 : 0;  // a loaded map is something to match against
}

void Mapper::placeObject(const MapObject& object, double merge_radius) {
  for (MapObject& o : objects_) {
    if (o.name == object.name && (o.position - object.position).norm() <= merge_radius) {
      o = object;
      return;
    }
  }
  objects_.push_back(object);
}

}  // namespace mapping
}  // namespace fleet_mapping
