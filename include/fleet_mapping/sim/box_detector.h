#pragma once
// The world's fixed cameras as object detectors of Objectron's output form: each projects every movable object's
// true upright box (9 keypoints, Objectron's order) and reports it when the object is in view and not hidden
// (rays to its centre and corners, the object itself excluded), with Gaussian pixel noise, optional dropouts
// and false detections. ROS-free; deterministic for a seed.
#include <array>
#include <random>
#include <string>
#include <vector>

#include "fleet_mapping/infrastructure/box_keypoints.h"
#include "fleet_mapping/infrastructure/camera_model.h"
#include "fleet_mapping/sim/ray_caster.h"
#include "fleet_mapping/sim/world.h"

namespace fleet_mapping {
namespace sim {

struct BoxDetectorSettings {
  double pixel_noise_px = 1.0;       // standard deviation of every keypoint's pixel noise
  double dropout_probability = 0.0;  // a visible object missed in a frame
  double false_detection_rate = 0.0; // false detections per camera frame (mean of a Poisson draw)
  int min_visible_corners = 4;       // of 8, inside the image and not hidden by something else
  double occlusion_tolerance = 0.02; // m: a hit this much nearer than the object's own surface hides a point
  uint64_t seed = 7;
  void validate() const;             // throws SettingsError naming the field
};

struct SimBoxDetection {
  std::string label, object;  // object: the world object's name ("" for a false detection)
  std::array<Eigen::Vector2d, infrastructure::kKeypoints> pixels;
  std::array<Eigen::Vector3d, infrastructure::kKeypoints> optical;  // keypoints in the camera's optical frame
  double score = 0.9;
};

// The camera's model: intrinsics from width, height and hfov; pose from position and target, or body rpy.
infrastructure::CameraModel cameraModelOf(const InfrastructureCamera& c);
// The true upright box of a world object (a cylinder's is the square around it); false if it has no prism.
bool objectBox(const World& world, const std::string& object, infrastructure::UprightBox& box);

class BoxDetector {
 public:
  explicit BoxDetector(const BoxDetectorSettings& s = {});
  // One frame of one camera over the world's objects; extra: other bodies that hide them (robots).
  std::vector<SimBoxDetection> detect(const World& world, const RayCaster& caster, const InfrastructureCamera& cam,
                                      const std::vector<Prism>& extra = {});

 private:
  bool visible(const World& world, const RayCaster& caster, const infrastructure::CameraModel& m,
               const infrastructure::BoxPoints& points, const std::string& object,
               const std::vector<Prism>& extra) const;
  SimBoxDetection observe(const infrastructure::CameraModel& m, const infrastructure::BoxPoints& points);
  SimBoxDetection falseDetection(const infrastructure::CameraModel& m, const InfrastructureCamera& cam);

  BoxDetectorSettings s_;
  std::mt19937_64 rng_;
};

}  // namespace sim
}  // namespace fleet_mapping
