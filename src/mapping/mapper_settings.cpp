#include "fleet_mapping/mapping/mapper_settings.h"

#include <cmath>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace mapping {

void MapperSettings::validate() const {
  require(resolution >= 0.001 && resolution <= 1.0, "resolution", "must be in [0.001, 1] m");
  require(floor_clearance >= 0.0, "floor_clearance", "must be >= 0 m");
  require(robot_height > floor_clearance, "robot_height", "must be above floor_clearance");
  require(min_range >= 0.0, "min_range", "must be >= 0 m");
  require(max_range > min_range && max_range <= 50.0, "max_range", "must be in (min_range, 50] m");
  require(bearing_step > 1e-5 && bearing_step < 0.1, "bearing_step", "must be in (1e-5, 0.1) rad");
  require(log_odds_hit > 0.0, "log_odds_hit", "must be > 0");
  require(log_odds_miss < 0.0, "log_odds_miss", "must be < 0");
  require(log_odds_min < 0.0 && log_odds_min >= -3.9, "log_odds_min", "must be in [-3.9, 0)");
  require(log_odds_max > 0.0 && log_odds_max <= 3.9, "log_odds_max", "must be in (0, 3.9]");
  require(range_noise_base >= 0.0 && range_noise_quadratic >= 0.0, "range_noise_*", "must be >= 0");
  require(recentre_sigmas >= 0.0 && recentre_sigmas <= 10.0, "recentre_sigmas", "must be in [0, 10]");
  require(free_threshold > 0.0 && free_threshold < occupied_threshold && occupied_threshold < 1.0,
          "occupied_threshold", "need 0 < free_threshold < occupied_threshold < 1");
}

}  // namespace mapping
}  // namespace fleet_mapping
