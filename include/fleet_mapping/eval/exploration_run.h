#pragma once
// A fleet exploring a simulated world without ROS (the same cores as the nodes): each robot's depth camera into one
// map (poses known: the simulator's truth, so the run measures exploration, not localisation), frontiers from the
// RRT detectors or the wavefront baseline, the assigner, the wavefront planner and the path follower. Used by
// bench_exploration and the exploration gtests.
#include <string>
#include <vector>

#include "fleet_mapping/exploration/frontier_assigner.h"
#include "fleet_mapping/exploration/frontier_filter.h"
#include "fleet_mapping/exploration/rrt_frontier_detector.h"
#include "fleet_mapping/sim/simulation.h"

namespace fleet_mapping {
namespace eval {

struct ExplorationRunOptions {
  std::vector<std::string> robots = {"robot1"};  // spawn points of the world file
  std::string urdf_xml;                          // unprefixed robot description
  bool rrt = true;                               // false: the wavefront baseline
  double resolution = 0.04;                      // m: the map the fleet builds and plans on (at 5 cm the mapped
                                                 // walls leave the office's 1.2 m door 1.03 m: too narrow)
  int unknown_cost = 60;                         // planner's extra step cost near unseen space (its default 10):
                                                 // at 10 paths cut through the unknown into unseen table faces
  double safety_margin = 0.0;                    // m beyond the circumscribed radius (the planner node adds 0.05)
  double time_limit = 900.0;                     // s (simulated)
  double cycle = 1.0;                            // s between frontier updates and assignments
  int global_iterations = 300, local_iterations = 100;  // RRT steps per cycle
  double no_progress_time = 30.0;                // s without getting 0.2 m nearer: the goal failed
  double target_coverage = 0.95;
  sim::SimSettings sim;
  exploration::RrtSettings rrt_settings;
  exploration::FilterSettings filter;
  exploration::AssignerSettings assigner;
  int frame_stride = 3;                          // map every n-th camera frame
};

struct ExplorationRunResult {
  std::vector<std::pair<double, double>> coverage;  // (time s, fraction of the reachable free area known)
  double time_to_target = -1.0;                     // s; -1: never
  double final_coverage = 0.0;
  bool explored = false;                            // ended because no frontier was left
  double duration = 0.0, distance = 0.0, idle_time = 0.0;  // s, m (all robots), s (all robots without a goal)
  unsigned collisions = 0;
  size_t goals = 0, failed_goals = 0;
  std::vector<double> global_iteration_ms;          // RRT global detector, per step (batches of a cycle)
  OccupancyGridData map, truth;                     // the fleet's map at the end (with where robots stood) and the
                                                    // ground truth (0: reachable free) the coverage counts against
};

ExplorationRunResult runExplorationInSim(const sim::World& world, const ExplorationRunOptions& options);

}  // namespace eval
}  // namespace fleet_mapping
