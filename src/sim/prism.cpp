#include "fleet_mapping/sim/prism.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fleet_mapping {
namespace sim {

Prism Prism::box(const Eigen::Vector2d& c, const Eigen::Vector2d& size, double yaw, double zmin, double zmax,
                 const std::string& label) {
  Prism p;
  p.shape = Shape::Box;
  p.center = c;
  p.half_size = 0.5 * size;
  p.yaw = yaw;
  p.zmin = zmin;
  p.zmax = zmax;
  p.label = label;
  return p;
}

Prism Prism::cylinder(const Eigen::Vector2d& c, double radius, double zmin, double zmax,
                      const std::string& label) {
  Prism p;
  p.shape = Shape::Cylinder;
  p.center = c;
  p.radius = radius;
  p.zmin = zmin;
  p.zmax = zmax;
  p.label = label;
  return p;
}

namespace {

// Slab test of one axis: narrows [t0, t1] to where lo <= o + t*d <= hi.
bool clipSlab(double o, double d, double lo, double hi, double& t0, double& t1) {
  if (std::abs(d) < 1e-12) return o >= lo && o <= hi;
  double a = (lo - o) / d, b = (hi - o) / d;
  if (a > b) std::swap(a, b);
  t0 = std::max(t0, a);
  t1 = std::min(t1, b);
  return t0 <= t1;
}

// Box footprint in its own frame.
bool boxInterval(const Prism& p, const Eigen::Vector2d& o, const Eigen::Vector2d& d, double& t0, double& t1) {
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  const Eigen::Vector2d r = o - p.center;
  const Eigen::Vector2d lo(c * r.x() + s * r.y(), -s * r.x() + c * r.y());
  const Eigen::Vector2d ld(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  t0 = -std::numeric_limits<double>::infinity();
  t1 = std::numeric_limits<double>::infinity();
  return clipSlab(lo.x(), ld.x(), -p.half_size.x(), p.half_size.x(), t0, t1) &&
         clipSlab(lo.y(), ld.y(), -p.half_size.y(), p.half_size.y(), t0, t1);
}

// Circle footprint: roots of |o + t d - c|^2 = r^2.
bool circleInterval(const Prism& p, const Eigen::Vector2d& o, const Eigen::Vector2d& d, double& t0, double& t1) {
  const Eigen::Vector2d r = o - p.center;
  const double a = d.squaredNorm();
  if (a < 1e-24) return false;
  const double b = r.dot(d), c = r.squaredNorm() - p.radius * p.radius;
  const double disc = b * b - a * c;
  if (disc < 0.0) return false;
  const double sq = std::sqrt(disc);
  t0 = (-b - sq) / a;
  t1 = (-b + sq) / a;
  return true;
}

}  // namespace

bool Prism::footprintInterval(const Eigen::Vector2d& o, const Eigen::Vector2d& d, double& t0, double& t1) const {
  return shape == Shape::Box ? boxInterval(*this, o, d, t0, t1) : circleInterval(*this, o, d, t0, t1);
}

bool Prism::containsXY(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d r = p - center;
  if (shape == Shape::Cylinder) return r.squaredNorm() <= radius * radius;
  const double c = std::cos(yaw), s = std::sin(yaw);
  return std::abs(c * r.x() + s * r.y()) <= half_size.x() && std::abs(-s * r.x() + c * r.y()) <= half_size.y();
}

double Prism::boundingRadius() const { return shape == Shape::Cylinder ? radius : half_size.norm(); }

Eigen::Vector2d Prism::halfExtentXY() const {
  if (shape == Shape::Cylinder) return Eigen::Vector2d::Constant(radius);
  const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
  return {c * half_size.x() + s * half_size.y(), s * half_size.x() + c * half_size.y()};
}

bool zSlabEntry(double t0, double t1, double oz, double dz, double zmin, double zmax, double& t_hit) {
  t0 = std::max(t0, 0.0);
  if (t0 > t1 || !clipSlab(oz, dz, zmin, zmax, t0, t1)) return false;
  t_hit = t0;
  return true;
}

bool intersect(const Prism& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double& t_hit) {
  double t0, t1;
  const Eigen::Vector2d oxy = o.head<2>(), dxy = d.head<2>();
  if (dxy.squaredNorm() < 1e-24) {
    if (!p.containsXY(oxy)) return false;
    t0 = 0.0;
    t1 = std::numeric_limits<double>::infinity();
  } else if (!p.footprintInterval(oxy, dxy, t0, t1)) {
    return false;
  }
  return zSlabEntry(t0, t1, o.z(), d.z(), p.zmin, p.zmax, t_hit);
}

}  // namespace sim
}  // namespace fleet_mapping
