#pragma once
// The baseline frontier detector (explore_lite's approach): breadth-first over the free cells reachable from the
// robots, collecting the frontier cells it meets; frontier cells that touch are one frontier, reported at its
// cell nearest the frontier's centroid, a long one in pieces of max_cells. Reads the map in place.
#include <vector>

#include "fleet_mapping/exploration/frontier.h"

namespace fleet_mapping {
namespace exploration {

struct WavefrontSettings {
  int min_cells = 5;    // smaller frontiers are noise
  int max_cells = 30;   // longer ones are reported in pieces (1.5 m at 5 cm): one room's edge is several goals
  void validate() const;
};

std::vector<Frontier> detectWavefrontFrontiers(const OccupancyGridData& g, const std::vector<Eigen::Vector2d>& starts,
                                               const WavefrontSettings& s = {});

}  // namespace exploration
}  // namespace fleet_mapping
