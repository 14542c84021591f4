#include "fleet_mapping/exploration/explorer_params.h"

#include <string>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace exploration {

ExplorerSettings readExplorerSettings(const ParamSource& p) {
  ExplorerSettings s;
  std::string detector = s.rrt ? "rrt" : "wavefront";
  p.read("detector", detector);
  require(detector == "rrt" || detector == "wavefront", "detector", "must be rrt or wavefront, not '" + detector + "'");
  s.rrt = detector == "rrt";
  p.read("wavefront_sweep", s.wavefront_sweep);
  p.read("keep_approach", s.keep_approach);
  p.read("map_resolution", s.map_resolution);
  p.read("footprint_radius", s.footprint_radius);
  p.read("global_iterations", s.global_iterations);
  p.read("local_iterations", s.local_iterations);
  p.read("approach_range", s.approach_range);
  p.read("approach_min_range", s.approach_min_range);
  p.read("no_progress_time", s.no_progress_time);
  p.read("progress_step", s.progress_step);
  p.read("approach_moved", s.approach_moved);
  p.read("start_time", s.start_time);
  p.read("finish_cycles", s.finish_cycles);
  p.read("max_attempts", s.max_attempts);
  p.read("retry_elsewhere", s.retry_elsewhere);
  p.read("unknown_clearance", s.unknown_clearance);
  p.read("rrt/eta", s.rrt_settings.eta);
  p.read("rrt/free_space_seeds", s.rrt_settings.free_space_seeds);
  p.read("rrt/seed", s.rrt_settings.seed);
  p.read("filter/cluster_radius", s.filter.cluster_radius);
  p.read("filter/robot_radius", s.filter.robot_radius);
  p.read("filter/sensor_range", s.filter.sensor_range);
  p.read("filter/camera_fov_deg", s.filter.camera_fov_deg);
  p.read("filter/min_gain", s.filter.min_gain);
  p.read("assigner/lambda", s.assigner.lambda);
  p.read("assigner/hysteresis", s.assigner.hysteresis);
  p.read("assigner/goal_match", s.assigner.goal_match);
  p.read("assigner/sensor_range", s.assigner.sensor_range);
  p.read("assigner/shared_discount", s.assigner.shared_discount);
  p.read("assigner/blacklist_radius", s.assigner.blacklist_radius);
  p.read("assigner/blacklist_time", s.assigner.blacklist_time);
  s.validate();
  return s;
}

}  // namespace exploration
}  // namespace fleet_mapping
