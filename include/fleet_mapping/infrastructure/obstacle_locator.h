#pragma once
// One moment of every fixed camera's detections -> the objects' upright boxes: detections joined across cameras
// (association), each group triangulated (or the one-camera floor fallback), implausible boxes refused.
#include <array>
#include <string>
#include <vector>

#include "fleet_mapping/infrastructure/box_triangulation.h"

namespace fleet_mapping {
namespace infrastructure {

struct LocatorSettings {
  double max_ray_distance = 0.3;  // m: centre rays of one object in two cameras pass this near
  double min_score = 0.5;         // detections below are ignored
  double max_box_size = 4.0;      // m: a larger estimated side is refused (a bad fit, not an obstacle)
  bool single_camera = true;      // groups seen by one camera use the floor fallback; false: ignored
  TriangulationSettings triangulation;
  void validate() const;          // throws SettingsError naming the field
};

struct BoxObservation {
  std::string label;
  double score = 1.0;
  std::array<Eigen::Vector2d, kKeypoints> pixels;
};

struct CameraFrame {
  CameraModel camera;
  std::vector<BoxObservation> boxes;
};

struct LocatedBox {
  std::string label;
  BoxEstimate estimate;
};

// Every object found; refused groups are counted in refused (when given).
std::vector<LocatedBox> locateBoxes(const std::vector<CameraFrame>& frames, const LocatorSettings& s,
                                    int* refused = nullptr);
// The box's footprint on the floor: its 4 bottom corners counter-clockwise, map frame.
std::vector<Eigen::Vector2d> footprintOf(const UprightBox& b);

}  // namespace infrastructure
}  // namespace fleet_mapping
