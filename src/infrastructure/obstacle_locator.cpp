#include "fleet_mapping/infrastructure/obstacle_locator.h"

#include <cmath>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/infrastructure/association.h"

namespace fleet_mapping {
namespace infrastructure {
namespace {

struct Ref {
  int frame, box;
};

bool plausible(const BoxEstimate& e, double max_size) {
  return e.ok && e.box.centre.allFinite() && e.box.size.allFinite() && std::isfinite(e.box.yaw) &&
         (e.box.size.array() > 0.0).all() && (e.box.size.array() <= max_size).all();
}

}  // namespace

void LocatorSettings::validate() const {
  auto need = [](bool ok, const char* field, const char* why) {
    if (!ok) throw SettingsError(std::string("obstacle locator ") + field + ": " + why);
  };
  need(max_ray_distance > 0.0 && max_ray_distance < 10.0, "max_ray_distance", "must be in (0, 10) m");
  need(min_score >= 0.0 && min_score <= 1.0, "min_score", "must be in [0, 1]");
  need(max_box_size > 0.0 && std::isfinite(max_box_size), "max_box_size", "must be > 0 m");
  triangulation.validate();
}

std::vector<LocatedBox> locateBoxes(const std::vector<CameraFrame>& frames, const LocatorSettings& s, int* refused) {
  std::vector<Detection> dets;
  std::vector<Ref> refs;
  for (size_t f = 0; f < frames.size(); ++f)
    for (size_t b = 0; b < frames[f].boxes.size(); ++b) {
      const BoxObservation& o = frames[f].boxes[b];
      if (o.score < s.min_score) continue;
      dets.push_back({static_cast<int>(f), o.label, frames[f].camera.ray(o.pixels[0])});
      refs.push_back({static_cast<int>(f), static_cast<int>(b)});
    }
  std::vector<LocatedBox> out;
  int bad = 0;
  for (const std::vector<int>& group : associate(dets, s.max_ray_distance)) {
    if (group.size() < 2 && !s.single_camera) continue;
    std::vector<BoxView> views;
    for (int i : group) views.push_back({&frames[refs[i].frame].camera, frames[refs[i].frame].boxes[refs[i].box].pixels});
    LocatedBox located{dets[group[0]].label, triangulateBox(views, s.triangulation)};
    if (plausible(located.estimate, s.max_box_size)) out.push_back(located);
    else ++bad;
  }
  if (refused) *refused = bad;
  return out;
}

std::vector<Eigen::Vector2d> footprintOf(const UprightBox& b) {
  const double c = std::cos(b.yaw), sn = std::sin(b.yaw), hx = 0.5 * b.size.x(), hy = 0.5 * b.size.y();
  std::vector<Eigen::Vector2d> out;
  for (const auto& [x, y] : {std::pair<double, double>{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}})
    out.emplace_back(b.centre.x() + c * x - sn * y, b.centre.y() + sn * x + c * y);
  return out;
}

}  // namespace infrastructure
}  // namespace fleet_mapping
