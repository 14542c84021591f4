#pragma once
// A fleet exploring a simulated world without ROS (the same cores as the nodes): each robot's depth camera into one
// map (poses known: the simulator's truth, so the run measures exploration, not localisation), the explorer (as
// exploration_node runs it), the wavefront planner and the path follower facing each frontier at the end. Used by
// bench_exploration and the exploration gtests.
#include <string>
#include <vector>

#include "fleet_mapping/exploration/explorer.h"
#include "fleet_mapping/sim/simulation.h"

namespace fleet_mapping {
namespace eval {

struct ExplorationRunOptions {
  std::vector<std::string> robots = {"robot1"};  // spawn points of the world file
  std::string urdf_xml;                          // unprefixed robot description
  double resolution = 0.04;                      // m: the map the fleet builds and plans on (at 5 cm the mapped
                                                 // walls leave the office's 1.2 m door 1.03 m: too narrow)
  bool unknown_traversable = false;              // false: robots drive only where the cameras have seen free space
                                                 // (through the unknown they touched obstacles they had not seen)
  double unknown_clearance = -1.0;               // m: the planner's (< 0: its robot radius, the whole footprint in
                                                 // seen space; 0: only the path's cells; at 0 a robot grazed a low
                                                 // coffee table its camera had not seen)
  double fallback_unknown_clearance = 0.4;       // m: when that finds no path, planned again with this (0.3: a
                                                 // robot turning there touched an unseen wall; 0.45: doors refused)
  int unknown_cost = 60;                         // with unknown traversable: the planner's extra step cost there
  double safety_margin = 0.0;                    // m beyond the circumscribed radius (the planner node adds 0.05)
  double time_limit = 900.0;                     // s (simulated)
  double cycle = 1.0;                            // s between explorer cycles
  double look_around_speed = 0.15;               // m/s per track of the turn on the spot each robot starts with (0: none)
  double yield_distance = 1.5;                   // m: a robot waits while one listed before it is this near ahead
  double replan_period = 2.0;                    // s: a kept goal is planned again this often (the planner node's)
  double target_coverage = 0.95;
  sim::SimSettings sim;
  exploration::ExplorerSettings explorer;        // its filter's robot_radius is raised to the planner's
  int frame_stride = 3;                          // map every n-th camera frame
};

struct ExplorationRunResult {
  std::vector<std::pair<double, double>> coverage;  // (time s, fraction of the reachable free area known)
  double time_to_target = -1.0;                     // s; -1: never
  double final_coverage = 0.0;
  bool explored = false;                            // ended because no frontier was left
  double duration = 0.0, distance = 0.0, idle_time = 0.0;  // s, m (all robots), s (all robots without a goal)
  unsigned collisions = 0, robot_contacts = 0;      // refused steps; of them, ones only another robot was in
  size_t goals = 0, failed_goals = 0;
  std::vector<double> global_iteration_ms;          // RRT global detector, per step (batches of a cycle)
  OccupancyGridData map, truth;                     // the fleet's map at the end (with where robots stood) and the
                                                    // ground truth (0: free that a robot can drive over: its footprint
                                                    // wherever its centre can get to) the coverage counts against
};

ExplorationRunResult runExplorationInSim(const sim::World& world, const ExplorationRunOptions& options);
// Fraction of truth's free cells (0) that map (any geometry) knows free: the runs' coverage, and exploration.test's.
double coverageOf(const OccupancyGridData& truth, const OccupancyGridData& map);
// The free area a robot of this radius can drive over: its footprint anywhere its centre can get to from start
// (clear of walls by radius); truth's other free cells (slivers of a real plan a laser saw into) become -1.
OccupancyGridData drivableArea(OccupancyGridData truth, double radius, const Eigen::Vector2d& start);

}  // namespace eval
}  // namespace fleet_mapping
