#pragma once
// What nodes need to know about the robot's body, read from its URDF (robot_description) with urdfdom:
// footprint, height, track width and where the depth camera sits. Metres, base_link frame.
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace fleet_mapping {
namespace robot {

struct RobotModelOptions {
  std::string prefix;  // TF prefix of every link, e.g. "robot1/" (empty for a single robot)
  std::string base_link = "base_link";
  std::string camera_frame = "camera_depth_optical_frame";
  std::string left_track = "left_track_link";
  std::string right_track = "right_track_link";
};

struct RobotModel {
  std::vector<Eigen::Vector2d> footprint;  // convex polygon, counter-clockwise, base_link frame
  double height = 0.0;                      // highest point of any collision shape above base_link
  double track_width = 0.0;                 // distance between the track centre lines
  Eigen::Isometry3d base_T_camera = Eigen::Isometry3d::Identity();  // optical frame in base_link

  double footprintRadius() const;  // circumscribed radius
};

class RobotModelError : public std::runtime_error {
 public:
  explicit RobotModelError(const std::string& what) : std::runtime_error(what) {}
};

// Throws RobotModelError naming the missing link or the malformed part.
RobotModel parseRobotModel(const std::string& urdf_xml, const RobotModelOptions& options = {});

}  // namespace robot
}  // namespace fleet_mapping
