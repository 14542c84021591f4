#pragma once
// Frontier points from the detectors -> frontiers worth a robot's trip: points within cluster_radius are one
// (their mean, moved to the nearest frontier cell within cluster_radius that is clear of obstacles by the robot's
// inflated radius: none there means it is known now, or too cramped for the robot); each frontier's information
// gain is the unknown area the depth camera would see from it: unknown cells within sensor_range in the best
// camera_fov wide sector, rays stopping at obstacles. Frontiers below min_gain are dropped.
#include <vector>

#include "fleet_mapping/exploration/frontier.h"

namespace fleet_mapping {
namespace exploration {

struct FilterSettings {
  double cluster_radius = 0.5;  // m
  double robot_radius = 0.45;   // m: the inflated radius; a frontier point nearer an obstacle moves to the nearest
                                // frontier cell of its cluster that is clear, and is dropped when there is none
  double sensor_range = 3.0;    // m: the depth camera's useful range
  double camera_fov_deg = 60.0; // its horizontal field of view
  double min_gain = 0.05;       // m2
  void validate() const;
};

std::vector<Frontier> filterFrontiers(const OccupancyGridData& g, const std::vector<Eigen::Vector2d>& points,
                                      const FilterSettings& s = {});
// Unknown area (m2) the camera sees from p in its best heading (rays cast over the grid, stopping at obstacles).
double informationGain(const OccupancyGridData& g, const Eigen::Vector2d& p, const FilterSettings& s);

}  // namespace exploration
}  // namespace fleet_mapping
