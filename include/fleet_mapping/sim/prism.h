#pragma once
// A convex vertical prism: a box or circle footprint extruded from zmin to zmax (metres, world frame).
// Walls, furniture, table legs and recognisable objects are all prisms.
#include <Eigen/Core>
#include <string>

namespace fleet_mapping {
namespace sim {

struct Prism {
  enum class Shape { Box, Cylinder };
  Shape shape = Shape::Box;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d half_size = Eigen::Vector2d::Constant(0.5);  // box, in its own frame
  double yaw = 0.0;                                              // box
  double radius = 0.5;                                           // cylinder
  double zmin = 0.0;
  double zmax = 1.0;
  std::string label;  // e.g. "wall", "table1/leg", "object/bin"

  static Prism box(const Eigen::Vector2d& c, const Eigen::Vector2d& size, double yaw, double zmin, double zmax,
                   const std::string& label);
  static Prism cylinder(const Eigen::Vector2d& c, double radius, double zmin, double zmax,
                        const std::string& label);

  // Interval [t0, t1] of the 2D line o + t*d inside the footprint; false if it misses.
  bool footprintInterval(const Eigen::Vector2d& o, const Eigen::Vector2d& d, double& t0, double& t1) const;
  bool containsXY(const Eigen::Vector2d& p) const;
  double boundingRadius() const;
  Eigen::Vector2d halfExtentXY() const;  // half size of the axis-aligned box around the footprint
};

// First t >= 0 in [t0, t1] at which z = oz + dz*t lies in [zmin, zmax]; false if none.
bool zSlabEntry(double t0, double t1, double oz, double dz, double zmin, double zmax, double& t_hit);

// First hit of the 3D ray o + t*d (any scale of d) with the prism, t >= 0.
bool intersect(const Prism& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double& t_hit);

}  // namespace sim
}  // namespace fleet_mapping
