#pragma once
// One exploration cycle for a fleet, ROS-free (exploration_node and the simulated runs call it): frontier points
// from the RRT detectors (one global tree, one local tree per robot) or the wavefront baseline, filtered, offered
// only where a robot can stand in known free space and see them (approach points), assigned by travel distance,
// and each robot's goal kept, changed or ended. A goal without progress_step of progress for no_progress_time has
// failed; failed and reached goals are blacklisted (what is still unknown at a reached one cannot be seen from
// there). A robot without a pose (no TF, nodes gone) gives its goal back. When only blacklisted frontiers are left the
// blacklist is forgotten, and a frontier is approached from elsewhere each time, max_attempts times at most.
// Explored: no robot has had anywhere to go for finish_cycles cycles.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "fleet_mapping/common/occupancy_grid.h"
#include "fleet_mapping/exploration/exploration_map.h"
#include "fleet_mapping/exploration/frontier_assigner.h"
#include "fleet_mapping/exploration/frontier_filter.h"
#include "fleet_mapping/exploration/rrt_frontier_detector.h"

namespace fleet_mapping {
namespace exploration {

struct ExplorerSettings {
  bool rrt = true;                        // false: the wavefront baseline
  // With rrt: a cycle whose trees leave every robot without a goal (none found, or only blacklisted ones) sweeps the
  // map with the wavefront detector too, so a frontier the trees have not reached yet (a shadow behind a crate, a
  // room that just joined the merged map) is not taken for "explored".
  bool wavefront_sweep = true;
  double map_resolution = 0.05;           // m: the map is coarsened to about this (0: as given)
  double footprint_radius = 0.0;          // m: where robots stood is marked free within this (0: not marked)
  int global_iterations = 300;            // global RRT steps per cycle
  int local_iterations = 100;             // per robot
  double approach_range = 2.4;            // m: the farthest a robot stands from the frontier it is sent to see
  double approach_min_range = 1.0;        // m: and the nearest where it can (the camera's blind range + its offset)
  double no_progress_time = 30.0;         // s
  double progress_step = 0.2;             // m nearer the approach point that counts as progress
  double approach_moved = 0.3;            // m: a kept goal whose approach point moves this far is sent again
  bool keep_approach = true;              // a goal's approach point stays while a robot there still sees its frontier
  double start_time = 5.0;                // s after the first cycle before "explored" can be said
  int finish_cycles = 3;
  int max_attempts = 3;                   // a frontier a goal ended at (reached or failed) this often is not offered
                                          // again; when only blacklisted ones are left the blacklist is forgotten
  double retry_elsewhere = 1.0;           // m: tried before, it is approached at least this far from where it was
                                          // (the shadow behind a low table is not seen again from the same side)
  double unknown_clearance = -1.0;        // m: approach points only where a robot gets through cells this far from
                                          // unknown ones (as a planner that keeps out of unseen space); < 0: anywhere
  RrtSettings rrt_settings;
  FilterSettings filter;
  AssignerSettings assigner;
  void validate() const;
};

struct RobotInput {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // the exploration map's frame
  bool available = true;                               // false: no pose now
};

struct RobotGoal {
  bool has_goal = false;
  bool changed = false;  // this cycle: a new goal, or its approach point moved (send it again)
  Eigen::Vector2d frontier = Eigen::Vector2d::Zero(), approach = Eigen::Vector2d::Zero();
  double gain = 0.0, distance = 0.0;  // m2, m (travel)
  double facing = 0.0;                // rad: heading from the approach point to the frontier
  std::string state = "idle";         // idle, exploring, no pose, explored
};

class Explorer {
 public:
  Explorer(const ExplorerSettings& s, size_t robots);  // validates; throws SettingsError
  // One cycle over the current map (its size may change between calls); each robot's goal after it.
  const std::vector<RobotGoal>& update(const OccupancyGridData& map, const std::vector<RobotInput>& robots, double now);
  // The robot's goal ended: reached (blacklisted too) or failed (no path, stuck).
  void goalDone(size_t robot, bool failed, double now);
  void release(size_t robot);  // its goal back to the others, not blacklisted (it could not be sent)
  bool explored() const { return empty_cycles_ >= s_.finish_cycles; }
  // "Explored" again only after finish_cycles more cycles with nowhere to go (a robot joined the map).
  void restartFinishCount() { empty_cycles_ = 0; }
  const std::vector<RobotGoal>& goals() const { return goals_; }
  const OccupancyGridData& map() const { return work_.map(); }  // the map the last cycle worked on (see ExplorationMap)
  const std::vector<Frontier>& frontiers() const { return frontiers_; }  // this cycle's, with an approach point
  const std::vector<Eigen::Vector2d>& frontierPoints() const { return points_; }  // the detectors' raw points
  const RrtFrontierDetector& globalTree() const { return global_; }
  const RrtFrontierDetector& localTree(size_t robot) const { return *local_[robot]; }
  size_t goalsGiven() const { return given_; }
  size_t goalsFailed() const { return failed_; }
  size_t sweepsThatFoundFrontiers() const { return sweeps_; }  // sweeps that found approachable frontiers
  double lastGlobalStepMs() const { return global_step_ms_; }  // per global RRT step, last cycle

 private:
  struct Progress {
    double best = 1e9, since = 0.0;
  };
  void detect(const OccupancyGridData& g, const std::vector<RobotInput>& robots);
  void sweep(const OccupancyGridData& g, const std::vector<RobotInput>& robots);
  void addCurrentGoals(const OccupancyGridData& g);
  void keepApproachable(const OccupancyGridData& g, const std::vector<RobotInput>& robots);
  std::vector<Eigen::Vector2d> triedFrom(const Eigen::Vector2d& frontier) const;
  bool keptApproach(const OccupancyGridData& g, const std::vector<uint8_t>& standable, const Eigen::Vector2d& frontier,
                    Eigen::Vector2d& at) const;
  std::vector<uint8_t> reachableThroughSeenSpace(const OccupancyGridData& g, const std::vector<RobotInput>& robots) const;
  void apply(size_t robot, const Assignment& a, double now);
  void checkProgress(size_t robot, const RobotInput& r, double now);
  Eigen::Vector2d approachOf(const Eigen::Vector2d& frontier) const;
  bool isFrontier(const Eigen::Vector2d& p) const;  // one of this cycle's frontiers is within goal_match

  ExplorerSettings s_;
  ExplorationMap work_;
  RrtFrontierDetector global_;
  std::vector<std::unique_ptr<RrtFrontierDetector>> local_;
  FrontierAssigner assigner_;
  std::vector<RobotGoal> goals_;
  std::vector<Progress> progress_;
  std::vector<Eigen::Vector2d> points_, approach_;  // approach_[i]: frontiers_[i]'s
  std::vector<Frontier> frontiers_;
  struct Tried {                                    // where a goal ended, and where it was seen from
    Eigen::Vector2d frontier, approach;
  };
  std::vector<Tried> tried_;
  int empty_cycles_ = 0;
  double first_cycle_ = -1.0, global_step_ms_ = 0.0;
  size_t given_ = 0, failed_ = 0, sweeps_ = 0;
};

}  // namespace exploration
}  // namespace fleet_mapping
