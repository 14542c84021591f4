#pragma once
// Small builders shared by the simulator tests: worlds from inline YAML, camera poses, the shipped URDF.
#include <Eigen/Geometry>
#include <fstream>
#include <sstream>
#include <string>

#include "fleet_mapping/common/text_file.h"
#include "fleet_mapping/sim/world_loader.h"

namespace fm_test {

inline std::string sourcePath(const std::string& rel) { return std::string(FM_SOURCE_DIR) + "/" + rel; }

inline std::string readFile(const std::string& path) { return fleet_mapping::readTextFile(path); }

inline fleet_mapping::sim::World worldFromYaml(const std::string& yaml) {
  return fleet_mapping::sim::parseWorld(yaml, "test.yaml", ".");
}

// world_T_optical for a camera at (x, y, z) looking along yaw, level (REP 103 optical axes).
inline Eigen::Isometry3d levelCamera(double x, double y, double z, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  Eigen::Matrix3d body_to_optical;
  body_to_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * body_to_optical;
  return t;
}

}  // namespace fm_test
