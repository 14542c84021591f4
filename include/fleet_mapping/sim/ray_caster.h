#pragma once
// Ray casting against a World: floor, prisms, map-image walls, plus per-call extra prisms (other robots).
#include <Eigen/Core>
#include <vector>

#include "fleet_mapping/sim/world.h"

namespace fleet_mapping {
namespace sim {

class RayCaster {
 public:
  explicit RayCaster(const World& world) : world_(world) {}

  // Distance t along o + t*d (d unit) to the first surface within max_t; +inf when nothing is hit.
  double cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_t,
              const std::vector<Prism>& extra = {}) const;

  // Fast path for a level sensor: every ray of an image column shares the horizontal direction u (unit).
  // For each slope k[i] (dz per metre of horizontal travel) writes the horizontal distance to the first hit
  // (+inf when none within max_h).
  void castColumn(const Eigen::Vector3d& o, const Eigen::Vector2d& u, const std::vector<double>& k, double max_h,
                  const std::vector<Prism>& extra, std::vector<double>& h_out) const;

 private:
  struct Span {
    double h0, h1, zmin, zmax;
  };
  void collectSpans(const Eigen::Vector3d& o, const Eigen::Vector2d& u, double max_h, const std::vector<Prism>& extra,
                    std::vector<Span>& spans) const;

  const World& world_;
};

}  // namespace sim
}  // namespace fleet_mapping
