#pragma once
// Settings of the grid planners, with defaults and validation. Metres, map frame.
#include <algorithm>
#include <string>

namespace fleet_mapping {
namespace planning {

struct PlannerSettings {
  std::string backend = "wavefront";  // wavefront | ompl_rrtconnect | ompl_rrtstar
  int occupied_threshold = 50;        // cells at or above are obstacles
  bool unknown_traversable = true;    // "plan as if there were no walls until seen"; false: the footprint stays
                                      // where the cameras have seen free space
  double robot_radius = 0.25;         // m: cells nearer an obstacle are blocked (the node reads the URDF)
  double clearance = 0.20;            // m beyond robot_radius over which a cost keeps paths off walls
  double cost_scaling_factor = 7.0;   // 1/m: costmap_2d's decay of that cost (raw maps; a costmap brings its own)
  int clearance_cost = 40;            // extra step cost at the inflation edge (costmap cost 252), decaying outwards
  double unknown_clearance = 0.0;     // m, unknown not traversable: cells this near unseen space are blocked too
                                      // (0: only unseen cells; up to robot_radius: the footprint in seen space, which
                                      // needs a robot that has looked all round itself: the camera's cone is narrow)
  int unknown_cost = 10;              // extra cost where the footprint would touch unseen space (a step costs 10)
  bool goal_directed = true;          // order the flood fill by cost + distance-to-start (A*): fewer cells
  double heuristic_weight = 1.25;     // that distance's weight (weighted A*, no reopening): 1 = least-cost paths;
                                      // above, a path at most that much dearer from far fewer cells in open space
  double corridor_half_width = 1.0;   // m: search first within this of the best route over 4 x 4-cell blocks; the
                                      // whole map only if that holds no path
  bool smooth = true;                 // line-of-sight shortcuts that never cross blocked cells
  double ompl_time_limit = 1.0;       // s, the OMPL backends

  void validate() const;  // throws SettingsError naming the field
  double unknownClearance() const { return std::min(unknown_clearance, robot_radius); }
  int maxCellCost() const { return clearance_cost + unknown_cost; }  // the dearest passable cell
};

}  // namespace planning
}  // namespace fleet_mapping
