#pragma once
// A fleet run scored against the simulator's world: coverage, the merged map's walls against the true ones,
// objects against the world's, collisions, time and traffic; and the pass/fail checks of the demo's summary.
// ROS-free.
#include <map>
#include <string>
#include <vector>

#include "fleet_mapping/common/occupancy_grid.h"
#include "fleet_mapping/common/pose2d.h"
#include "fleet_mapping/fleet_run/run_log.h"
#include "fleet_mapping/mapping/map_objects_file.h"
#include "fleet_mapping/sim/world.h"

namespace fleet_mapping {
namespace fleet_run {

struct ScoringSettings {
  double resolution = 0.05;      // m: the truth and the maps are compared on this grid
  double wall_tolerance = 0.10;  // m: a mapped wall this near a true one is right, and the reverse
  double band_low = 0.05, band_high = 0.34;  // m: what the robots' mappers see (floor clearance, robot height)
  double robot_radius = 0.0;     // m, > 0: only the free area a robot this size can drive over counts (and the
                                 // walls beside it); 0: every free cell joined to the first robot's spawn point
  // A map's frame is arbitrary (its first odometry error moves all of it): each map is scored where its walls fit
  // the world best within this of its given frame (steps of half a cell and 0.25 deg); 0: scored where it is.
  double align_window = 0.3;       // m each way
  double align_window_deg = 3.0;   // each way
  void validate() const;
};

struct ObjectFound {
  std::string robot, name;
  double x = 0.0, y = 0.0;  // world frame
  double error = -1.0;      // m to the world's nearest object of its name; < 0: the world has none
};

struct Alignment {
  Pose2D offset;                    // in the map's frame: where its walls fit best against where they were given
  double precision_as_given = 0.0;  // the precision before it
  double window_m = 0.0, window_deg = 0.0;  // searched within (ScoringSettings' align_window, align_window_deg)
};

struct RobotFigures {
  std::string robot;
  double own_precision = 0.0, own_recall = 0.0;  // its own map laid at its true spawn pose (aligned): the map's own error
  Alignment own_alignment;
  bool placed = false;
  double placement_error_m = -1.0, placement_error_deg = -1.0;  // the merger's placement against the spawn poses
};

struct RunFigures {
  double coverage = 0.0;  // of the free area the robots can reach, known in the merged map
  size_t robots_placed = 0, robots = 0;
  double merged_wall_precision = 0.0, merged_wall_recall = 0.0;
  Alignment merged_alignment;
  std::vector<RobotFigures> robot_figures;
  std::vector<ObjectFound> objects;
  double object_error_max_m = -1.0;  // < 0: no object found
  unsigned collisions = 0;
  double run_minutes = 0.0;
  double bytes_per_s_per_robot_max = 0.0;
  std::string end_reason;
};

// The merged map, whose frame is world_T_merged in the world, scored against the world; each robot's map and
// objects are in its map frame, which starts at its spawn pose.
struct RunInputs {
  const sim::World* world = nullptr;
  const RunLog* log = nullptr;
  OccupancyGridData merged;
  Pose2D world_T_merged;
  std::map<std::string, OccupancyGridData> robot_maps;
  std::vector<std::pair<std::string, std::vector<mapping::MapObject>>> robot_objects;
};
RunFigures scoreRun(const RunInputs& in, const ScoringSettings& s);

struct Bounds {  // the demo's own bounds (issue 18's)
  double coverage = 0.95, precision = 0.85, recall = 0.8, object_error_m = 0.10, minutes = 15.0;
  unsigned collisions = 0;
  bool objects_expected = true;  // a run with a recorded object must find it
};

struct Check {
  std::string name, value, bound;
  bool pass = false;
};
std::vector<Check> checkRun(const RunFigures& f, const Bounds& b);

// results/summary.txt in the figure convention: "coverage: 0.962 fraction", ...
std::string summaryText(const RunFigures& f);

}  // namespace fleet_run
}  // namespace fleet_mapping
