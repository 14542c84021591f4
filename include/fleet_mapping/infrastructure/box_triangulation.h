#pragma once
// One object's box from its keypoints in several fixed cameras: each keypoint's rays meet in the point nearest
// them all (closed-form least squares), an upright box is fitted to the 9 points, then refined over the
// reprojection error in every camera (Levenberg-Marquardt on centre, size and yaw, Eigen; 7 parameters and
// at most 72 residuals need no solver library). A camera whose keypoints stay far off is dropped and the box
// refitted; a box whose bottom comes out near the floor is refitted standing on it. One camera alone: its bottom
// corners' rays meet the floor, flagged as the weaker estimate.
#include <string>
#include <vector>

#include "fleet_mapping/infrastructure/box_keypoints.h"
#include "fleet_mapping/infrastructure/camera_model.h"

namespace fleet_mapping {
namespace infrastructure {

struct TriangulationSettings {
  int max_iterations = 15;
  double outlier_px = 8.0;     // a camera whose rms reprojection error stays above this is dropped
  bool floor_fallback = true;  // one camera: the box from where its bottom corners' rays meet the floor
  double floor_z = 0.0;        // m, world
  double floor_snap = 0.1;     // m: a box whose bottom comes out this near the floor stands on it (refitted so); 0: off
  void validate() const;       // throws SettingsError naming the field
};

// One camera's view of the object: 9 keypoints in Objectron's order, in pixels.
struct BoxView {
  const CameraModel* camera = nullptr;
  std::array<Eigen::Vector2d, kKeypoints> pixels;
};

struct BoxEstimate {
  bool ok = false;
  std::string why;             // when not ok
  UprightBox box;
  double rms_px = 0.0;         // reprojection error over the cameras used
  int cameras = 0;             // used (after outliers)
  bool from_floor = false;     // the one-camera fallback: weaker
  bool on_floor = false;       // fitted with its bottom on the floor
};

// The point nearest every ray (least squares); false when the rays are (nearly) parallel.
bool nearestPoint(const std::vector<Ray>& rays, Eigen::Vector3d& p);
BoxEstimate triangulateBox(const std::vector<BoxView>& views, const TriangulationSettings& s = {});
// rms reprojection error of box in the views, pixels.
double reprojectionRms(const UprightBox& box, const std::vector<BoxView>& views);

}  // namespace infrastructure
}  // namespace fleet_mapping
