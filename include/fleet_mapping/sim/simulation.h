#pragma once
// The whole simulated fleet, ROS-free: robots on tracked bases in one world, their odometry and depth
// cameras, stepped at a fixed rate. Deterministic for a seed. Time in seconds since the start.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "fleet_mapping/robot/robot_model.h"
#include "fleet_mapping/sim/depth_camera.h"
#include "fleet_mapping/sim/ray_caster.h"
#include "fleet_mapping/sim/tracked_base.h"
#include "fleet_mapping/sim/wheel_odometry.h"
#include "fleet_mapping/sim/world.h"

namespace fleet_mapping {
namespace sim {

struct SimSettings {
  double physics_rate_hz = 100.0;
  double command_timeout = 0.5;  // s without a command -> tracks stop
  uint64_t seed = 1;
  bool robots_visible = true;    // robots appear in each other's cameras and block each other
  DepthCameraSettings camera;
  TrackedBaseSettings base;      // track_width is replaced by the URDF's
  OdometryDriftSettings drift;
  void validate() const;
};

struct SimRobot {
  std::string name;
  robot::RobotModel model;
  TrackedBase base;
  WheelOdometry odometry;
  double cmd_left = 0.0, cmd_right = 0.0;
  double last_command_time = -1e9;
  unsigned collisions = 0;   // steps refused because the footprint would touch an obstacle
  unsigned robot_contacts = 0;  // of those, ones where only another robot was in the way
  uint64_t frames = 0;
};

class Simulation {
 public:
  Simulation(World world, const SimSettings& settings);

  size_t addRobot(const std::string& name, const robot::RobotModel& model, const Pose2D& start);
  // Track speed command (m/s); the twist form converts with the robot's track width.
  void commandTracks(size_t robot, double left, double right);
  void commandTwist(size_t robot, double v, double w);
  void step();  // one physics step of 1 / physics_rate_hz

  double time() const { return time_; }
  double dt() const { return 1.0 / s_.physics_rate_hz; }
  const World& world() const { return world_; }
  const SimSettings& settings() const { return s_; }
  const DepthCamera& camera() const { return camera_; }
  size_t robotCount() const { return robots_.size(); }
  const SimRobot& robot(size_t i) const { return robots_[i]; }
  long findRobot(const std::string& name) const;  // -1 when unknown

  Eigen::Isometry3d cameraPose(size_t robot) const;  // world_T_optical
  // Moves a world object to (x, y) with yaw (a cylinder ignores it); false when there is no such object.
  bool moveObject(const std::string& name, double x, double y, double yaw);
  std::vector<Prism> robotBodies() const { return bodiesExcept(robots_.size()); }
  const RayCaster& caster() const { return caster_; }
  DepthImage renderCamera(size_t robot);             // next frame of that robot's camera

 private:
  std::vector<Prism> bodiesExcept(size_t robot) const;
  Prism body(const SimRobot& r) const;

  World world_;
  SimSettings s_;
  RayCaster caster_;
  DepthCamera camera_;
  std::vector<SimRobot> robots_;
  double time_ = 0.0;
};

}  // namespace sim
}  // namespace fleet_mapping
