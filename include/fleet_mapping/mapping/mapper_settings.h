#pragma once
// Settings of the RGB-D band mapper, with defaults and validation (metres, radians, log-odds).
#include <cmath>
#include <string>

namespace fleet_mapping {
namespace mapping {

struct MapperSettings {
  double resolution = 0.01;      // m per cell
  double floor_clearance = 0.05; // points below this height (above the floor) are floor: free space
  double robot_height = 0.40;    // points above this are passable overhangs (the node reads the URDF)
  double min_range = 0.3;        // nearer points are the robot itself or sensor noise (m, horizontal)
  double max_range = 4.0;        // hits beyond are not marked; clearing stops here (m, horizontal)
  double bearing_step = 0.1 * M_PI / 180.0;  // angular bins of the band scan (rad)
  double log_odds_hit = 0.85;    // ln(0.7 / 0.3)
  double log_odds_miss = -0.4;
  double log_odds_min = -2.0;    // clamps: evidence fades, so moved objects and noise are forgotten
  double log_odds_max = 3.5;
  double occupied_threshold = 0.65;  // export: probability above -> 100
  double free_threshold = 0.35;      // export: probability below -> 0
  bool clear_along_floor = true;     // floor seen out to r also clears the bearing out to r
  // Depth noise of the sensor, sigma(r) = base + quadratic * (r - 0.4)^2 (Kinect-like defaults). Per bearing
  // the obstacle is the mean of the points within 3 sigma of the nearest one, not the nearest itself
  // (the nearest of many noisy points sits ~2.5 sigma in front of the surface).
  double range_noise_base = 0.0012;
  double range_noise_quadratic = 0.0019;
  // > 0: the obstacle is then averaged again over the points within this many sigma of that mean, either side.
  // The first mean leans towards the sensor by an amount that depends on how many points fell in the bin (more
  // at the image's edges), so a wall seen at the edge and in the middle lands in two places; 0: off.
  double recentre_sigmas = 0.0;

  void validate() const;  // throws SettingsError naming the field
};

}  // namespace mapping
}  // namespace fleet_mapping
