#include "fleet_mapping/infrastructure/association.h"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace fleet_mapping {
namespace infrastructure {

namespace {

Eigen::Vector3d at(const Ray& r, double t) { return r.origin + std::max(0.0, t) * r.direction; }

// The point of ray r nearest point p.
double along(const Ray& r, const Eigen::Vector3d& p) { return std::max(0.0, (p - r.origin).dot(r.direction)); }

}  // namespace

double rayDistance(const Ray& a, const Ray& b) {
  const Eigen::Vector3d w = a.origin - b.origin;
  const double c = a.direction.dot(b.direction), d = a.direction.dot(w), e = b.direction.dot(w);
  const double den = 1.0 - c * c;
  double s = den > 1e-12 ? (c * e - d) / den : 0.0, t = den > 1e-12 ? (e - c * d) / den : e;
  if (s < 0.0 || t < 0.0) {  // the nearest points of the lines lie behind an origin: clamp, then refine once
    s = std::max(0.0, s), t = along(b, at(a, s)), s = along(a, at(b, t));
  }
  return (at(a, s) - at(b, t)).norm();
}

std::vector<std::vector<int>> associate(const std::vector<Detection>& dets, double max_ray_distance) {
  std::vector<std::tuple<double, int, int>> pairs;
  for (size_t i = 0; i < dets.size(); ++i)
    for (size_t j = i + 1; j < dets.size(); ++j) {
      if (dets[i].camera == dets[j].camera || dets[i].label != dets[j].label) continue;
      const double d = rayDistance(dets[i].centre, dets[j].centre);
      if (d <= max_ray_distance) pairs.emplace_back(d, static_cast<int>(i), static_cast<int>(j));
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> group(dets.size());
  std::iota(group.begin(), group.end(), 0);
  std::vector<std::vector<int>> members(dets.size());
  for (size_t i = 0; i < dets.size(); ++i) members[i] = {static_cast<int>(i)};
  auto hasCamera = [&](int g, int camera) {
    return std::any_of(members[g].begin(), members[g].end(), [&](int m) { return dets[m].camera == camera; });
  };
  for (const auto& [d, i, j] : pairs) {
    const int gi = group[i], gj = group[j];
    if (gi == gj) continue;
    const bool clash = std::any_of(members[gj].begin(), members[gj].end(), [&](int m) { return hasCamera(gi, dets[m].camera); });
    if (clash) continue;  // one detection per camera and object
    for (int m : members[gj]) group[m] = gi, members[gi].push_back(m);
    members[gj].clear();
  }
  std::vector<std::vector<int>> out;
  for (auto& m : members)
    if (!m.empty()) std::sort(m.begin(), m.end()), out.push_back(m);
  return out;
}

}  // namespace infrastructure
}  // namespace fleet_mapping
