#include "fleet_mapping/infrastructure/infrastructure_params.h"

namespace fleet_mapping {
namespace infrastructure {

LocatorSettings readLocatorSettings(const ParamSource& p, const std::string& prefix) {
  LocatorSettings s;
  p.read(prefix + "max_ray_distance", s.max_ray_distance);
  p.read(prefix + "min_score", s.min_score);
  p.read(prefix + "max_box_size", s.max_box_size);
  p.read(prefix + "single_camera", s.single_camera);
  TriangulationSettings& t = s.triangulation;
  p.read(prefix + "max_iterations", t.max_iterations);
  p.read(prefix + "outlier_px", t.outlier_px);
  p.read(prefix + "floor_fallback", t.floor_fallback);
  p.read(prefix + "floor_z", t.floor_z);
  p.read(prefix + "floor_snap", t.floor_snap);
  s.validate();
  return s;
}

TrackerSettings readTrackerSettings(const ParamSource& p, const std::string& prefix) {
  TrackerSettings s;
  p.read(prefix + "distance_threshold", s.distance_threshold);
  p.read(prefix + "time_threshold", s.time_threshold);
  p.read(prefix + "settle_tolerance", s.settle_tolerance);
  p.read(prefix + "match_distance", s.match_distance);
  s.validate();
  return s;
}

MapEditSettings readMapEditSettings(const ParamSource& p, const std::string& prefix) {
  MapEditSettings s;
  p.read(prefix + "clear_margin", s.clear_margin);
  p.read(prefix + "max_side", s.max_side);
  p.read(prefix + "occupied_threshold", s.occupied_threshold);
  s.validate();
  return s;
}

}  // namespace infrastructure
}  // namespace fleet_mapping
