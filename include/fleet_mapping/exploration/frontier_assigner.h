#pragma once
// Which frontier each robot explores next: the one that maximises gain - lambda * travel distance (the robot's
// own distance over the map, not the straight line). Robots are served best pair first; a frontier within
// sensor_range of a goal already given has its gain discounted, so two robots do not go to one place. A robot
// keeps its goal unless another scores hysteresis times better. A goal that failed is blacklisted for a while.
#include <string>
#include <vector>

#include "fleet_mapping/exploration/frontier.h"
#include "fleet_mapping/exploration/travel_distance.h"

namespace fleet_mapping {
namespace exploration {

struct AssignerSettings {
  double lambda = 0.5;            // m2 of gain one metre of driving is worth
  double hysteresis = 1.5;        // a new goal must score this many times the kept one
  double goal_match = 0.6;        // m: a frontier this near a robot's goal is that goal still
  double sensor_range = 3.0;      // m: frontiers this near another robot's goal lose gain
  double shared_discount = 0.8;   // the gain lost (fraction) at the other goal itself, falling to 0 at sensor_range
  double blacklist_radius = 0.8;  // m
  double blacklist_time = 120.0;  // s
  void validate() const;
};

struct RobotPlan {
  std::string name;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  bool has_goal = false;
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  const TravelDistance* travel = nullptr;  // from its position; required
};

struct Assignment {
  bool has_goal = false;  // false: nothing reachable for this robot
  bool kept = false;      // its previous goal
  Frontier frontier;
  double score = 0.0, distance = 0.0;
};

class FrontierAssigner {
 public:
  explicit FrontierAssigner(const AssignerSettings& s = {});
  // One assignment per robot, in the robots' order.
  std::vector<Assignment> assign(const std::vector<Frontier>& frontiers, const std::vector<RobotPlan>& robots, double now);
  void blacklist(const Eigen::Vector2d& goal, double now);  // it failed: no path, stuck, no progress
  bool blacklisted(const Eigen::Vector2d& p, double now) const;
  void clearBlacklist() { banned_.clear(); }

 private:
  struct Banned {
    Eigen::Vector2d at;
    double until;
  };
  double score(const Frontier& f, double distance) const { return f.gain - s_.lambda * distance; }

  AssignerSettings s_;
  std::vector<Banned> banned_;
};

}  // namespace exploration
}  // namespace fleet_mapping
