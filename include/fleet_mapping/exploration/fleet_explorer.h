#pragma once
// Exploration for a fleet whose robots are placed in the merged map at different times (unknown initial poses):
// placed robots share one Explorer over the merged map; a robot the merger has not placed yet explores its own map
// alone, with its local detector (RRT) or the wavefront, until it is placed: then its own-map goal ends (not
// blacklisted) and the fleet gives it one. Each goal says which map it is in.
#include <memory>
#include <vector>

#include "fleet_mapping/exploration/explorer.h"

namespace fleet_mapping {
namespace exploration {

struct FleetRobotInput {
  RobotInput merged;                           // pose in the merged map; available false: not placed (or no pose)
  RobotInput own;                              // pose in its own map: used while it is not placed
  const OccupancyGridData* own_map = nullptr;  // its own map (nullptr: none yet)
};

class FleetExplorer {
 public:
  FleetExplorer(const ExplorerSettings& s, size_t robots);  // validates; throws SettingsError
  // One cycle: the merged map (nullptr: none yet) and each robot; each robot's goal after it.
  const std::vector<RobotGoal>& update(const OccupancyGridData* merged, const std::vector<FleetRobotInput>& robots,
                                       double now);
  bool onOwnMap(size_t robot) const { return alone_.at(robot); }  // its goal is in its own map's frame
  void goalDone(size_t robot, bool failed, double now);            // as Explorer's, for the map the goal is in
  void release(size_t robot);
  bool explored() const;  // the merged map explored and every robot exploring alone done with its own map
  const std::vector<RobotGoal>& goals() const { return goals_; }
  const Explorer& fleet() const { return fleet_; }  // the merged map's explorer (markers, counts)
  size_t goalsGiven() const;
  size_t goalsFailed() const;

 private:
  Explorer& alone(size_t robot);

  ExplorerSettings solo_settings_;
  Explorer fleet_;
  std::vector<std::unique_ptr<Explorer>> solo_;  // made when a robot first explores alone
  std::vector<bool> alone_;
  std::vector<RobotGoal> goals_;
  bool merged_seen_ = false;
};

}  // namespace exploration
}  // namespace fleet_mapping
