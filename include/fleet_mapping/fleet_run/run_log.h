#pragma once
// What a fleet run records as it goes, for the demo's report: coverage over time, each robot's true path and
// state, when each robot was placed in the merged map, collisions, the network traffic. The monitor node fills it
// and writes it under the results directory as CSV; the report reads it back. ROS-free.
#include <map>
#include <string>
#include <vector>

#include "fleet_mapping/fleet_run/node_load.h"
#include "fleet_mapping/fleet_run/stage_log.h"

namespace fleet_mapping {
namespace fleet_run {

struct CoverageSample {
  double t = 0.0;              // s of sim time since the run started
  double known_free_m2 = 0.0;  // free area the merged map knows
  double coverage = 0.0;       // of the world's free area the robots can reach
};

struct PoseSample {  // the simulator's truth, in the world frame
  double t = 0.0;
  std::string robot;
  double x = 0.0, y = 0.0, yaw = 0.0;
};

struct PlacementEvent {  // a robot's map placed in (or dropped from) the merged map
  double t = 0.0;
  std::string robot;
  bool placed = false;
  double confidence = 0.0;  // the merger's, 0 when it gave none (known poses)
};

struct RobotRecord {
  std::string state;            // exploration's last word on it
  unsigned collisions = 0;      // simulator steps refused because it would have touched something
  unsigned objects = 0;         // recognised objects on its map
  double bytes_sent = 0.0;      // B/s it published that crosses the network, averaged over the run
  double bytes_received = 0.0;  // B/s it subscribed to from the base station
  bool placed = false;          // at the end: the merger's transform from the merged map to its map frame
  double placed_x = 0.0, placed_y = 0.0, placed_yaw = 0.0;
};

struct RunLog {
  std::vector<CoverageSample> coverage;
  std::vector<PoseSample> poses;
  std::vector<PlacementEvent> placements;
  std::map<std::string, RobotRecord> robots;
  std::map<std::string, NodeLoad> node_loads;  // per ROS node on the machine that ran the monitor
  std::map<StageKey, StageTiming> stages;      // per node and stage, from the nodes' ~stage_timings
  double duration = 0.0;       // s of sim time
  double wall_minutes = 0.0;
  std::string end_reason;      // "explored" or "time limit"
};

// Writes coverage.csv, trajectories.csv, placements.csv, robots.csv, nodes.csv, stages.csv and run.csv in dir;
// throws std::runtime_error if it cannot.
void writeRunLog(const RunLog& log, const std::string& dir);
// Reads them back; a missing or malformed file is a std::runtime_error naming it and the line (stages.csv may be
// missing: runs logged before it).
RunLog readRunLog(const std::string& dir);

// Is the robot placed at the end of the log (its last placement event placed it)?
bool placedAtEnd(const RunLog& log, const std::string& robot);

// One line for the terminal: "t  120 s  coverage  52 %  placed 2/3  objects 1  robot1 exploring, ...  collisions 0".
std::string progressLine(const RunLog& log, double t);

}  // namespace fleet_run
}  // namespace fleet_mapping
