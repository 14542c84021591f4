#include "fleet_mapping/exploration/fleet_explorer.h"

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace exploration {
namespace {

// A robot alone has only its local tree (RRT) or the wavefront: no global tree on a map it alone sees.
ExplorerSettings soloSettings(ExplorerSettings s) {
  s.global_iterations = 0;
  return s;
}

}  // namespace

FleetExplorer::FleetExplorer(const ExplorerSettings& s, size_t robots)
    : solo_settings_(soloSettings(s)), fleet_(s, robots), solo_(robots), alone_(robots, false), goals_(robots) {}

const std::vector<RobotGoal>& FleetExplorer::update(const OccupancyGridData* merged,
                                                    const std::vector<FleetRobotInput>& robots, double now) {
  require(robots.size() == goals_.size(), "robots", "one input per robot the explorer was made for");
  std::vector<RobotInput> in;
  for (const FleetRobotInput& r : robots) in.push_back(r.merged);
  if (merged) fleet_.update(*merged, in, now), merged_seen_ = true;
  for (size_t i = 0; i < robots.size(); ++i) {
    const FleetRobotInput& r = robots[i];
    const bool was = alone_[i];
    alone_[i] = !r.merged.available && r.own.available && r.own_map != nullptr;
    if (was && !alone_[i]) solo_[i]->release(0);  // placed (or gone): the fleet takes over
    if (was && r.merged.available) fleet_.restartFinishCount();  // placed: its part of the merged map is new
    goals_[i] = merged_seen_ ? fleet_.goals()[i] : RobotGoal{};
    if (!alone_[i]) continue;
    goals_[i] = alone(i).update(*r.own_map, {r.own}, now)[0];
    goals_[i].state = "alone: " + goals_[i].state;
  }
  return goals_;
}

void FleetExplorer::goalDone(size_t robot, bool failed, double now) {
  if (alone_.at(robot)) solo_[robot]->goalDone(0, failed, now);
  else fleet_.goalDone(robot, failed, now);
  goals_[robot].has_goal = false;
}

void FleetExplorer::release(size_t robot) {
  if (alone_.at(robot)) solo_[robot]->release(0);
  else fleet_.release(robot);
  goals_[robot].has_goal = false;
}

bool FleetExplorer::explored() const {
  bool any_alone = false;
  for (size_t i = 0; i < alone_.size(); ++i) {
    if (!alone_[i]) continue;
    if (!solo_[i]->explored()) return false;
    any_alone = true;
  }
  return merged_seen_ ? fleet_.explored() : any_alone;
}

size_t FleetExplorer::goalsGiven() const {
  size_t n = fleet_.goalsGiven();
  for (const auto& s : solo_) n += s ? s->goalsGiven() : 0;
  return n;
}

size_t FleetExplorer::goalsFailed() const {
  size_t n = fleet_.goalsFailed();
  for (const auto& s : solo_) n += s ? s->goalsFailed() : 0;
  return n;
}

Explorer& FleetExplorer::alone(size_t robot) {
  if (!solo_[robot]) solo_[robot] = std::make_unique<Explorer>(solo_settings_, 1);
  return *solo_[robot];
}

}  // namespace exploration
}  // namespace fleet_mapping
