#pragma once
// Runs the mapper on a simulated drive without ROS (same cores as the nodes), and scores the map against
// the world's ground truth. Used by eval_mapping, bench_mapper and the mapping gtests.
#include <map>
#include <string>

#include "fleet_mapping/mapping/depth_odometry.h"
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
};

// The ground truth a 2D mapper should produce: obstacles reaching into [zmin, zmax], free where the robot
// can get to from start (flood fill), -1 elsewhere. World frame.
OccupancyGridData groundTruthGrid(const sim::World& world, double resolution, double zmin, double zmax,
                                  const Pose2D& start);

MappingRunResult runMappingInSim(const sim::World& world, const MappingRunOptions& options);

}  // namespace eval
}  // namespace fleet_mapping
