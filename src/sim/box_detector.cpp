#include "fleet_mapping/sim/box_detector.h"

#include <cmath>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace sim {
namespace {

using infrastructure::BoxPoints;
using infrastructure::CameraModel;
using infrastructure::UprightBox;

const Prism* objectPrism(const World& world, const std::string& object) {
  const std::string label = "object/" + object;
  for (const Prism& p : world.prisms)
    if (p.label == label) return &p;
  return nullptr;
}

}  // namespace

void BoxDetectorSettings::validate() const {
  auto need = [](bool ok, const char* field, const char* why) {
    if (!ok) throw SettingsError(std::string("box detector ") + field + ": " + why);
  };
  need(pixel_noise_px >= 0.0 && std::isfinite(pixel_noise_px), "pixel_noise_px", "must be >= 0");
  need(dropout_probability >= 0.0 && dropout_probability <= 1.0, "dropout_probability", "must be in [0, 1]");
  need(false_detection_rate >= 0.0 && false_detection_rate < 100.0, "false_detection_rate", "must be in [0, 100)");
  need(min_visible_corners >= 0 && min_visible_corners <= 8, "min_visible_corners", "must be in [0, 8]");
  need(occlusion_tolerance >= 0.0 && occlusion_tolerance < 1.0, "occlusion_tolerance", "must be in [0, 1) m");
}

CameraModel cameraModelOf(const InfrastructureCamera& c) {
  CameraModel m;
  m.k = CameraModel::intrinsics(c.width, c.height, c.hfov_deg * M_PI / 180.0);
  m.world_T_optical = c.has_target ? CameraModel::lookAt(c.position, c.target) : CameraModel::fromBodyRpy(c.position, c.rpy);
  return m;
}

bool objectBox(const World& world, const std::string& object, UprightBox& box) {
  const Prism* p = objectPrism(world, object);
  if (!p) return false;
  const bool is_box = p->shape == Prism::Shape::Box;
  const Eigen::Vector2d half = is_box ? p->half_size : Eigen::Vector2d::Constant(p->radius);
  box.centre = Eigen::Vector3d(p->center.x(), p->center.y(), 0.5 * (p->zmin + p->zmax));
  box.size = Eigen::Vector3d(2.0 * half.x(), 2.0 * half.y(), p->zmax - p->zmin);
  box.yaw = is_box ? p->yaw : 0.0;
  return true;
}

BoxDetector::BoxDetector(const BoxDetectorSettings& s) : s_(s), rng_(s.seed) { s_.validate(); }

std::vector<SimBoxDetection> BoxDetector::detect(const World& world, const RayCaster& caster,
                                                 const InfrastructureCamera& cam,
                                                 const std::vector<Prism>& extra) {
  const CameraModel m = cameraModelOf(cam);
  std::vector<SimBoxDetection> out;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (const WorldObject& o : world.objects) {
    UprightBox box;
    if (!objectBox(world, o.name, box)) continue;
    const BoxPoints points = infrastructure::boxKeypoints(box);
    if (!visible(world, caster, m, points, o.name, extra) || uniform(rng_) < s_.dropout_probability) continue;
    SimBoxDetection d = observe(m, points);
    d.label = o.label, d.object = o.name;
    out.push_back(d);
  }
  std::poisson_distribution<int> false_count(s_.false_detection_rate);
  for (int i = s_.false_detection_rate > 0.0 ? false_count(rng_) : 0; i > 0; --i) out.push_back(falseDetection(m, cam));
  return out;
}

// The centre in view and unhidden, and enough corners in the image and not behind something else.
bool BoxDetector::visible(const World& world, const RayCaster& caster, const CameraModel& m, const BoxPoints& points,
                          const std::string& object, const std::vector<Prism>& extra) const {
  const Prism& self = *objectPrism(world, object);
  const Eigen::Vector3d o = m.world_T_optical.translation();
  int corners = 0;
  for (int k = 0; k < infrastructure::kKeypoints; ++k) {
    Eigen::Vector2d px;
    if (!m.project(points[k], px) || !m.inImage(px)) {
      if (k == 0) return false;
      continue;
    }
    const Eigen::Vector3d d = (points[k] - o).normalized();
    double t_self = (points[k] - o).norm();
    intersect(self, o, d, t_self);  // where the ray meets the object itself (its own far corners are no occlusion)
    const bool hidden = caster.cast(o, d, t_self, extra) < t_self - s_.occlusion_tolerance;
    if (k == 0 && hidden) return false;
    corners += k > 0 && !hidden;
  }
  return corners >= s_.min_visible_corners;
}

SimBoxDetection BoxDetector::observe(const CameraModel& m, const BoxPoints& points) {
  std::normal_distribution<double> noise(0.0, s_.pixel_noise_px);
  SimBoxDetection d;
  const Eigen::Isometry3d optical_T_world = m.world_T_optical.inverse();
  for (int k = 0; k < infrastructure::kKeypoints; ++k) {
    d.optical[k] = optical_T_world * points[k];
    d.pixels[k] = CameraModel::pixelOf(m.k, d.optical[k]);
    if (s_.pixel_noise_px > 0.0) d.pixels[k] += Eigen::Vector2d(noise(rng_), noise(rng_));
  }
  return d;
}

// A box of random size a few metres in front of the camera, labelled like a real class.
SimBoxDetection BoxDetector::falseDetection(const CameraModel& m, const InfrastructureCamera& cam) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  UprightBox box;
  const Eigen::Vector2d px(u(rng_) * cam.width, u(rng_) * cam.height);
  const infrastructure::Ray r = m.ray(px);
  box.centre = r.origin + r.direction * (1.0 + 5.0 * u(rng_));
  box.size = Eigen::Vector3d::Constant(0.2 + 0.6 * u(rng_));
  box.yaw = 2.0 * M_PI * u(rng_);
  SimBoxDetection d = observe(m, infrastructure::boxKeypoints(box));
  d.label = "box", d.score = 0.3 + 0.4 * u(rng_);
  return d;
}

}  // namespace sim
}  // namespace fleet_mapping
