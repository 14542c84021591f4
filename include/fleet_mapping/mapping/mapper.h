#pragma once
// The RGB-D band mapper: a cloud and the sensor pose from odometry in, a growing 1 cm occupancy grid and
// the map -> odom correction out. Per cloud: build the band scan in odom, predict it into the map with the
// current correction, match it against the map so far, correct, then insert (hits and cleared rays).
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fleet_mapping/common/occupancy_grid.h"
#include "fleet_mapping/common/pose2d.h"
#include "fleet_mapping/common/point_view.h"
#include "fleet_mapping/mapping/band_scan.h"
#include "fleet_mapping/mapping/grid_inserter.h"
#include "fleet_mapping/mapping/mapper_settings.h"
#include "fleet_mapping/mapping/scan_matcher.h"
#include "fleet_mapping/mapping/tiled_grid.h"

namespace fleet_mapping {
namespace mapping {

struct InsertReport {
  bool inserted = false;
  size_t cells_updated = 0;
  MatchResult match;  // match.ok when the correction was updated from this cloud
  std::string why;    // when !inserted
};

// An object placed on the map (from the recogniser): name, map-frame position, belief 0..1.
struct MapObject {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double belief = 0.0;
};

// The grid value (int8 log-odds steps) above which a cell counts as occupied (MapperSettings::occupied_threshold).
int occupiedSteps(const MapperSettings& s);

class Mapper {
 public:
  Mapper(const MapperSettings& mapping, const MatcherSettings& matching);

  // cloud in the sensor frame; odom_T_sensor from TF (z up, floor at z = 0 in odom).
  InsertReport insert(const PointView& cloud, const Eigen::Isometry3d& odom_T_sensor);

  // Recovering (a tracker that lost its place): scans are matched with these (wider) windows, and one that does not
  // match is not inserted (a coasted pose would smear the map); nullopt: back to normal.
  void setRecovery(const std::optional<MatcherSettings>& wide);
  bool recovering() const { return recovery_ != nullptr; }

  // A band scan already in the map frame, inserted as it is (no matching): a local map started from old scans.
  void insertScan(const BandScan& map_frame_scan);
  // The grid drawn again from these scans alone (map frame): after a loop closure moved them.
  void rebuild(const std::vector<BandScan>& map_frame_scans);

  const Pose2D& mapToOdom() const { return map_T_odom_; }
  // Where odom starts in the map (a known initial pose); identity by default.
  void setMapToOdom(const Pose2D& p) { map_T_odom_ = p; }
  OccupancyGridData occupancy(const CellBox* canvas = nullptr) const;  // see TiledGrid::toOccupancy
  const TiledGrid& grid() const { return grid_; }
  const BandScan& lastScan() const { return last_scan_; }  // map frame
  const MapperSettings& settings() const { return s_; }

  // Start from a saved map (throws SettingsError when its resolution differs).
  void loadMap(const OccupancyGridData& map);
  // Keeps an object in the map frame; one seen again within `merge_radius` updates that entry.
  void placeObject(const MapObject& object, double merge_radius = 0.3);
  const std::vector<MapObject>& objects() const { return objects_; }

 private:
  MapperSettings s_;
  TiledGrid grid_;
  GridInserter inserter_;
  ScanMatcher matcher_;
  MatcherSettings m_;
  std::unique_ptr<ScanMatcher> recovery_;
  Pose2D map_T_odom_;
  BandScan last_scan_;
  std::vector<MapObject> objects_;
  size_t inserted_ = 0;
};

}  // namespace mapping
}  // namespace fleet_mapping
