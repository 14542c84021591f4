#include "fleet_mapping/exploration/explorer.h"

#include <algorithm>
#include <cmath>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/common/stopwatch.h"
#include "fleet_mapping/exploration/travel_distance.h"
#include "fleet_mapping/exploration/wavefront_frontier_detector.h"

namespace fleet_mapping {
namespace exploration {

namespace {

// Where the robots with a pose are.
std::vector<Eigen::Vector2d> positionsOf(const std::vector<RobotInput>& robots) {
  std::vector<Eigen::Vector2d> at;
  for (const RobotInput& r : robots)
    if (r.available) at.push_back(r.position);
  return at;
}

// The wavefront detector's frontiers from those places, as raw frontier points.
std::vector<Eigen::Vector2d> wavefrontPoints(const OccupancyGridData& g, const std::vector<Eigen::Vector2d>& at) {
  std::vector<Eigen::Vector2d> points;
  for (const Frontier& f : detectWavefrontFrontiers(g, at)) points.push_back(f.point);
  return points;
}

}  // namespace

void ExplorerSettings::validate() const {
  require(map_resolution >= 0.0 && footprint_radius >= 0.0, "map_resolution/footprint_radius", "must be >= 0 m");
  require(global_iterations >= 0 && local_iterations >= 0, "global/local_iterations", "must be >= 0");
  require(approach_range > 0.0 && approach_min_range >= 0.0, "approach_range/approach_min_range", "must be > 0 m, >= 0 m");
  require(no_progress_time > 0.0 && progress_step > 0.0, "no_progress_time/progress_step", "must be > 0");
  require(approach_moved > 0.0, "approach_moved", "must be > 0 m");
  require(start_time >= 0.0 && finish_cycles >= 1, "start_time/finish_cycles", "must be >= 0 s, >= 1");
  require(max_attempts >= 1, "max_attempts", "must be >= 1");
  require(retry_elsewhere >= 0.0, "retry_elsewhere", "must be >= 0 m");
  require(std::isfinite(unknown_clearance), "unknown_clearance", "must be a number of metres (< 0: not used)");
  rrt_settings.validate();
  filter.validate();
  assigner.validate();
}

Explorer::Explorer(const ExplorerSettings& s, size_t robots)
    : s_(s), work_(s.map_resolution, s.footprint_radius), global_(s.rrt_settings), assigner_(s.assigner), goals_(robots), progress_(robots) {
  s_.validate();
  RrtSettings local = s_.rrt_settings;
  local.reset_after_frontier = true;
  for (size_t i = 0; i < robots; ++i) local_.push_back(std::make_unique<RrtFrontierDetector>(local));
}

const std::vector<RobotGoal>& Explorer::update(const OccupancyGridData& map, const std::vector<RobotInput>& robots,
                                               double now) {
  require(robots.size() == goals_.size(), "robots", "one input per robot the explorer was made for");
  const std::vector<Eigen::Vector2d> at = positionsOf(robots);
  const OccupancyGridData& g = work_.update(map, at);
  if (first_cycle_ < 0.0) first_cycle_ = now;
  for (RobotGoal& goal : goals_) goal.changed = false;
  detect(g, robots);
  frontiers_ = filterFrontiers(g, points_, s_.filter);
  addCurrentGoals(g);
  keepApproachable(g, robots);
  const std::vector<uint8_t> standable = standableCells(g, s_.filter.robot_radius);
  std::vector<std::unique_ptr<TravelDistance>> travel(robots.size());
  std::vector<RobotPlan> plans(robots.size());
  for (size_t i = 0; i < robots.size(); ++i) {
    RobotGoal& goal = goals_[i];
    if (!robots[i].available) {  // its goal goes back to the others, not on the blacklist
      goal = RobotGoal{}, goal.state = "no pose";
      continue;
    }
    checkProgress(i, robots[i], now);
    travel[i] = std::make_unique<TravelDistance>(g, standable, robots[i].position);
    plans[i] = {"", robots[i].position, goal.has_goal, goal.frontier, travel[i].get()};
  }
  std::vector<Assignment> a = assigner_.assign(frontiers_, plans, now);
  auto given = [&] { return std::any_of(a.begin(), a.end(), [](const Assignment& x) { return x.has_goal; }); };
  const bool busy = std::any_of(goals_.begin(), goals_.end(), [](const RobotGoal& x) { return x.has_goal; });
  if (!given() && !busy && s_.rrt && s_.wavefront_sweep) {  // the trees left nobody a goal: sweep the whole map
    sweep(g, robots);
    a = assigner_.assign(frontiers_, plans, now);
  }
  if (!given() && !busy && !frontiers_.empty()) {  // only blacklisted ones left, each tried under max_attempts times
    assigner_.clearBlacklist();
    a = assigner_.assign(frontiers_, plans, now);
  }
  bool any = false;
  for (size_t i = 0; i < robots.size(); ++i) {
    if (robots[i].available) apply(i, a[i], now);
    any = any || goals_[i].has_goal;
  }
  // An all-unknown map (a mapper just started) has no frontier either, and with no robot to go nothing is
  // reached: neither is explored.
  const bool known = std::any_of(g.data.begin(), g.data.end(), [](int8_t v) { return isFree(v); });
  const bool anyone = std::any_of(robots.begin(), robots.end(), [](const RobotInput& r) { return r.available; });
  empty_cycles_ = any || !known || !anyone || now - first_cycle_ < s_.start_time ? 0 : empty_cycles_ + 1;
  if (explored())
    for (RobotGoal& goal : goals_) goal.state = "explored";
  return goals_;
}

void Explorer::goalDone(size_t robot, bool failed, double now) {
  RobotGoal& goal = goals_.at(robot);
  if (!goal.has_goal) return;
  assigner_.blacklist(goal.frontier, now);
  tried_.push_back({goal.frontier, goal.approach});
  failed_ += failed;
  goal = RobotGoal{};
}

void Explorer::release(size_t robot) { goals_.at(robot) = RobotGoal{}; }

// Raw frontier points: RRT (the global tree keeps growing; each local tree starts at its robot), or the wavefront.
void Explorer::detect(const OccupancyGridData& g, const std::vector<RobotInput>& robots) {
  const std::vector<Eigen::Vector2d> at = positionsOf(robots);
  if (!s_.rrt) {
    points_ = wavefrontPoints(g, at);
    return;
  }
  if (global_.nodes() == 0 && !at.empty()) global_.reset(g, at);
  const auto t0 = SteadyClock::now();
  points_ = global_.grow(g, s_.global_iterations);
  global_step_ms_ = s_.global_iterations > 0 ? msSince(t0) / s_.global_iterations : 0.0;
  for (size_t i = 0; i < robots.size(); ++i) {
    if (!robots[i].available) continue;
    local_[i]->reset(g, {robots[i].position});
    const std::vector<Eigen::Vector2d> found = local_[i]->grow(g, s_.local_iterations);
    points_.insert(points_.end(), found.begin(), found.end());
  }
}

// Every frontier the wavefront finds from the robots, filtered and kept as the trees' are (sweeps_ counts cycles it
// found some).
void Explorer::sweep(const OccupancyGridData& g, const std::vector<RobotInput>& robots) {
  points_ = wavefrontPoints(g, positionsOf(robots));
  frontiers_ = filterFrontiers(g, points_, s_.filter);
  keepApproachable(g, robots);
  sweeps_ += !frontiers_.empty();
}

// Only frontiers a robot can be sent to see: a known free cell clear of obstacles and unknown by its radius, in
// sight of the frontier and within approach_range (and, with unknown_clearance, one a robot gets to through seen
// space: a room seen through a door whose frame is not seen yet is approached from the door's side first).
void Explorer::keepApproachable(const OccupancyGridData& g, const std::vector<RobotInput>& robots) {
  std::vector<uint8_t> known = standableKnownCells(g, s_.filter.robot_radius + 0.5 * g.resolution);
  if (s_.unknown_clearance >= 0.0) {
    const std::vector<uint8_t> reach = reachableThroughSeenSpace(g, robots);
    for (size_t i = 0; i < known.size(); ++i) known[i] = known[i] && reach[i];
  }
  std::vector<Frontier> kept;
  approach_.clear();
  for (const Frontier& f : frontiers_) {
    Eigen::Vector2d at;
    const std::vector<Eigen::Vector2d> seen_from = triedFrom(f.point);
    if (static_cast<int>(seen_from.size()) >= s_.max_attempts) continue;
    if (!keptApproach(g, known, f.point, at) &&
        !approachPoint(g, known, f.point, s_.approach_range, at, s_.approach_min_range, seen_from, s_.retry_elsewhere))
      continue;
    kept.push_back(f), approach_.push_back(at);
  }
  frontiers_ = std::move(kept);
}

// Where goals that ended at this frontier (within blacklist_radius) were approached from.
std::vector<Eigen::Vector2d> Explorer::triedFrom(const Eigen::Vector2d& frontier) const {
  std::vector<Eigen::Vector2d> from;
  for (const Tried& t : tried_)
    if ((t.frontier - frontier).norm() <= s_.assigner.blacklist_radius) from.push_back(t.approach);
  return from;
}

// With keep_approach, the approach point of a robot's goal on the same frontier while it still sees the frontier from
// there: the detectors' points move along a frontier every cycle, and the nearest place to see it from jumped around
// a 1 m ring (office run q20c: robot1 sent 0.6-1.2 m elsewhere nearly every second for 40 s, never arriving).
bool Explorer::keptApproach(const OccupancyGridData& g, const std::vector<uint8_t>& standable, const Eigen::Vector2d& frontier,
                            Eigen::Vector2d& at) const {
  if (!s_.keep_approach) return false;
  for (const RobotGoal& goal : goals_)
    if (goal.has_goal && (goal.frontier - frontier).norm() < s_.assigner.goal_match &&
        stillApproaches(g, standable, goal.approach, frontier, s_.approach_range))
      return at = goal.approach, true;
  return false;
}

// Cells some robot can drive to keeping unknown_clearance from unseen cells and its radius from obstacles.
std::vector<uint8_t> Explorer::reachableThroughSeenSpace(const OccupancyGridData& g, const std::vector<RobotInput>& robots) const {
  std::vector<uint8_t> open = standableCells(g, s_.filter.robot_radius);
  const std::vector<uint8_t> seen = clearOfUnknown(g, s_.unknown_clearance);
  for (size_t i = 0; i < open.size(); ++i) open[i] = open[i] && seen[i];
  std::vector<uint8_t> reach(g.cells(), 0);
  for (const RobotInput& r : robots) {
    if (!r.available) continue;
    const TravelDistance from(g, open, r.position);
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x)
        reach[static_cast<size_t>(y) * g.width + x] |= from.reaches(x, y);
  }
  return reach;
}

// A goal still on the edge of the unknown stays a candidate though the detectors missed it this cycle (RRT points
// fall anywhere along a frontier): without it hysteresis has nothing to keep and goals flip every cycle.
void Explorer::addCurrentGoals(const OccupancyGridData& g) {
  for (const RobotGoal& goal : goals_) {
    if (!goal.has_goal) continue;
    if (isFrontier(goal.frontier)) continue;
    const std::vector<Frontier> still = filterFrontiers(g, {goal.frontier}, s_.filter);
    frontiers_.insert(frontiers_.end(), still.begin(), still.end());
  }
}

bool Explorer::isFrontier(const Eigen::Vector2d& p) const {
  const auto near = [&](const Frontier& f) { return (f.point - p).norm() < s_.assigner.goal_match; };
  return std::any_of(frontiers_.begin(), frontiers_.end(), near);
}

Eigen::Vector2d Explorer::approachOf(const Eigen::Vector2d& frontier) const {
  for (size_t i = 0; i < frontiers_.size(); ++i)
    if ((frontiers_[i].point - frontier).norm() < 1e-9) return approach_[i];
  return frontier;
}

// A robot with nothing reachable keeps the goal it drives to (even one whose frontier was seen meanwhile: it ends
// there; dropping such goals at once made one office run stop at 0.937); otherwise the assignment becomes its goal.
void Explorer::apply(size_t robot, const Assignment& a, double now) {
  RobotGoal& goal = goals_[robot];
  if (!a.has_goal) {
    if (!goal.has_goal) goal.state = "idle";
    return;
  }
  const bool same = goal.has_goal && (a.frontier.point - goal.frontier).norm() < s_.assigner.goal_match;
  const Eigen::Vector2d approach = approachOf(a.frontier.point);
  goal.changed = !same || (approach - goal.approach).norm() >= s_.approach_moved;
  if (!same) progress_[robot] = {1e9, now}, ++given_;
  if (goal.changed) goal.approach = approach;
  goal.has_goal = true, goal.frontier = a.frontier.point, goal.gain = a.frontier.gain, goal.distance = a.distance;
  goal.facing = std::atan2(goal.frontier.y() - goal.approach.y(), goal.frontier.x() - goal.approach.x());
  goal.state = "exploring";
}

// No progress_step nearer its approach point for no_progress_time: the goal failed.
void Explorer::checkProgress(size_t robot, const RobotInput& r, double now) {
  RobotGoal& goal = goals_[robot];
  if (!goal.has_goal) return;
  Progress& p = progress_[robot];
  const double d = (goal.approach - r.position).norm();
  if (d < p.best - s_.progress_step) p.best = d, p.since = now;
  if (now - p.since > s_.no_progress_time) goalDone(robot, true, now);
}

}  // namespace exploration
}  // namespace fleet_mapping
