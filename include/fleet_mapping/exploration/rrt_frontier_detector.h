#pragma once
// RRT frontier detection (Umari and Mukhopadhyay, IROS 2017) without copying the map: a tree of free points grows
// towards uniform samples over the map by at most eta per step; a step that would enter unknown space reports a
// frontier (the last free point before it) and a step into an obstacle is dropped. The global detector keeps one
// tree for the whole run, seeded at the robots and in the known free space around them (no clicks); a local one
// starts again at its robot after every frontier it finds. Deterministic for a seed.
#include <cstdint>
#include <random>
#include <vector>

#include "fleet_mapping/exploration/frontier.h"

namespace fleet_mapping {
namespace exploration {

struct RrtSettings {
  double eta = 0.5;                  // m: the longest step
  bool reset_after_frontier = false; // true: a local detector
  int free_space_seeds = 20;         // extra roots on known free cells reachable from the robots (global only)
  uint64_t seed = 1;
  void validate() const;
};

class RrtFrontierDetector {
 public:
  explicit RrtFrontierDetector(const RrtSettings& s = {});
  // Starts the tree again at these points (the robots); a global detector adds free-space seeds from g.
  void reset(const OccupancyGridData& g, const std::vector<Eigen::Vector2d>& roots);
  // iterations steps over g (read in place, its size may change between calls); the frontier points found.
  std::vector<Eigen::Vector2d> grow(const OccupancyGridData& g, int iterations);
  size_t nodes() const { return nodes_.size(); }
  const std::vector<Eigen::Vector2d>& tree() const { return nodes_; }
  const std::vector<int>& parents() const { return parents_; }

 private:
  enum class Step { Free, Obstacle, Unknown };
  Step walk(const OccupancyGridData& g, const Eigen::Vector2d& a, const Eigen::Vector2d& b, Eigen::Vector2d& last_free) const;
  int nearest(const Eigen::Vector2d& p) const;
  void add(const Eigen::Vector2d& p, int parent);
  void rebucket(const OccupancyGridData& g);

  RrtSettings s_;
  std::mt19937_64 rng_;
  std::vector<Eigen::Vector2d> nodes_, roots_;
  std::vector<int> parents_;
  // Nodes by square buckets of side 2 eta over the map's extent (searched in rings around a sample).
  Eigen::Vector2d lo_ = Eigen::Vector2d::Zero();
  int bw_ = 0, bh_ = 0;
  double bucket_ = 1.0;
  std::vector<std::vector<int>> buckets_;
};

}  // namespace exploration
}  // namespace fleet_mapping
