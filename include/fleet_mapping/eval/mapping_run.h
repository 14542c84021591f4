#pragma once
// Runs the mapper on a simulated drive without ROS (same cores as the nodes), and scores the map against
// the world's ground truth. Used by eval_mapping, bench_mapper and the mapping gtests.
#include <map>
#include <string>

#include "fleet_mapping/mapping/depth_odometry.h"
#include "fleet_mapping/mapping/loop_closure.h"
#include "fleet_mapping/mapping/map_accuracy.h"
#include "fleet_mapping/mapping/mapper.h"
#include "fleet_mapping/sim/route.h"
#include "fleet_mapping/sim/simulation.h"

namespace fleet_mapping {
namespace eval {

struct MappingRunOptions {
  std::string robot = "robot1";   // a robot of the world file: where the drive starts
  std::string urdf_xml;           // unprefixed robot description
  sim::SimSettings sim;
  mapping::MapperSettings mapper;  // robot_height is replaced by the URDF's
  mapping::MatcherSettings matcher;
  sim::Route route;
  // Two or more: instead of the route, a path follower on the ground truth drives from each to the next (world
  // frame, m) until the last or waypoint_time_limit.
  std::vector<Eigen::Vector2d> waypoints;
  double waypoint_time_limit = 600.0;  // s (simulated)
  bool loop_closure = false;           // the mapper with submaps, loop search and a pose graph
  mapping::LoopClosureSettings loops;
  int frame_stride = 1;            // map every n-th camera frame
  // true: odom comes from the depth camera (DepthOdometry fed the route's track commands) instead of the wheels;
  // its motion model is the simulator's slip (a calibrated robot), track width the URDF's.
  bool depth_odometry = false;
  mapping::DepthOdometrySettings depth;
};

struct MappingRunResult {
  mapping::Mapper mapper;
  OccupancyGridData truth;
  mapping::MapAccuracy accuracy;
  double final_position_error = 0.0;  // estimated (map) pose against ground truth, m
  double final_yaw_error = 0.0;       // rad
  double odom_position_error = 0.0;   // raw odometry against ground truth, m
  size_t frames = 0, matches = 0;
  double insert_ms_median = 0.0;      // band scan + matching + insertion
  std::map<std::string, size_t> match_refusals;  // why matches were not applied, counted
  std::map<std::string, size_t> odometry_states;  // depth odometry: frames per state
  double odometry_ms_median = 0.0;                 // depth odometry per frame
  size_t loops_closed = 0, nodes = 0;              // loop closure
  std::map<std::string, size_t> loop_searches;      // per node: why no loop (or "closed"), counted
  double loop_search_ms_max = 0.0, loop_optimise_ms_max = 0.0, loop_render_ms_max = 0.0;
  bool reached_last_waypoint = false;
};

// The ground truth a 2D mapper should produce: obstacles reaching into [zmin, zmax], free where the robot
// can get to from start (flood fill), -1 elsewhere. World frame.
OccupancyGridData groundTruthGrid(const sim::World& world, double resolution, double zmin, double zmax,
                                  const Pose2D& start);

MappingRunResult runMappingInSim(const sim::World& world, const MappingRunOptions& options);

// How far the map's occupied cells inside [lo, hi] (world frame, m) lie from the truth's nearest wall: where a loop
// closes, a map whose two passes disagree shows double walls. Mean and 95th percentile, m; NaN when none.
struct WallError {
  double mean = 0.0, p95 = 0.0;
  size_t cells = 0;
};
WallError wallErrorIn(const OccupancyGridData& map, const OccupancyGridData& truth, const Eigen::Vector2d& lo,
                      const Eigen::Vector2d& hi);

}  // namespace eval
}  // namespace fleet_mapping
