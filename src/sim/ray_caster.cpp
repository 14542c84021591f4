#include "fleet_mapping/sim/ray_caster.h"

#include <algorithm>
#include <limits>

namespace fleet_mapping {
namespace sim {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// The floor is the plane z = 0.
double floorHit(double oz, double dz) { return (dz < -1e-12 && oz > 0.0) ? -oz / dz : kInf; }

void castPrisms(const std::vector<Prism>& prisms, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double& best) {
  for (const Prism& p : prisms) {
    double t;
    if (intersect(p, o, d, t) && t < best) best = t;
  }
}
}  // namespace

double RayCaster::cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_t,
                       const std::vector<Prism>& extra) const {
  double best = floorHit(o.z(), d.z());
  castPrisms(world_.prisms, o, d, best);
  castPrisms(extra, o, d, best);
  double t;
  if (world_.grid_walls.intersect(o, d, std::min(best, max_t), t) && t < best) best = t;
  return best <= max_t ? best : kInf;
}

void RayCaster::collectSpans(const Eigen::Vector3d& o, const Eigen::Vector2d& u, double max_h,
                             const std::vector<Prism>& extra, std::vector<Span>& spans) const {
  spans.clear();
  const Eigen::Vector2d oxy = o.head<2>();
  auto add = [&](const std::vector<Prism>& prisms) {
    for (const Prism& p : prisms) {
      double h0, h1;
      if (p.footprintInterval(oxy, u, h0, h1) && h1 >= 0.0 && h0 <= max_h) spans.push_back({h0, h1, p.zmin, p.zmax});
    }
  };
  add(world_.prisms);
  add(extra);
  const double wall_h = world_.grid_walls.wallHeight();
  world_.grid_walls.visitRuns(oxy, u, max_h, [&](double h0, double h1) {
    spans.push_back({h0, h1, 0.0, wall_h});
    return true;
  });
  std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.h0 < b.h0; });
}

void RayCaster::castColumn(const Eigen::Vector3d& o, const Eigen::Vector2d& u, const std::vector<double>& k,
                           double max_h, const std::vector<Prism>& extra, std::vector<double>& h_out) const {
  thread_local std::vector<Span> spans;
  collectSpans(o, u, max_h, extra, spans);
  h_out.resize(k.size());
  for (size_t i = 0; i < k.size(); ++i) {
    double best = floorHit(o.z(), k[i]);
    for (const Span& s : spans) {
      if (std::max(s.h0, 0.0) >= best) break;  // sorted: nothing nearer can follow
      double h;
      if (zSlabEntry(s.h0, s.h1, o.z(), k[i], s.zmin, s.zmax, h) && h < best) best = h;
    }
    h_out[i] = best <= max_h ? best : kInf;
  }
}

}  // namespace sim
}  // namespace fleet_mapping
