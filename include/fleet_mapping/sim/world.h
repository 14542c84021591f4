#pragma once
// The simulated building: walls, furniture and objects (all vertical prisms), optional walls from a map
// image, where robots start, and fixed infrastructure cameras. Metres and radians, world frame, z up.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "fleet_mapping/common/pose2d.h"
#include "fleet_mapping/sim/grid_walls.h"
#include "fleet_mapping/sim/prism.h"

namespace fleet_mapping {
namespace sim {

struct RobotSpawn {
  std::string name;  // also its ROS namespace and TF prefix
  Pose2D pose;
};

// A recognisable object: its name and the prisms that make it up.
struct WorldObject {
  std::string name;
  std::string shape;  // "box" or "cylinder"
  std::string label;  // its class for the infrastructure cameras' detector (default: the shape)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // centre of the footprint, base height
};

// A fixed camera on the building (used by the infrastructure-camera issue).
struct InfrastructureCamera {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  // roll, pitch, yaw of the camera body (x forward)
  bool has_target = false;                          // else rpy places it
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // a point it looks at
  int width = 640;
  int height = 480;
  double hfov_deg = 60.0;
};

struct World {
  std::string name;
  std::vector<Prism> prisms;
  GridWalls grid_walls;
  std::vector<WorldObject> objects;
  std::vector<RobotSpawn> robots;
  std::vector<InfrastructureCamera> cameras;

  // Axis-aligned bounds of everything in the world (xy), metres.
  void boundsXY(Eigen::Vector2d& lo, Eigen::Vector2d& hi) const;
  const RobotSpawn* findRobot(const std::string& name) const;
};

}  // namespace sim
}  // namespace fleet_mapping
