#pragma once
// A planar pose (metres, radians) and the few operations on it everything else needs.
#include <cmath>

namespace fleet_mapping {

struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

// Angle folded into (-pi, pi].
inline double wrapAngle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

// a * b: b expressed in a's frame, returned in a's parent frame.
inline Pose2D compose(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, wrapAngle(a.yaw + b.yaw)};
}

// a^-1: the parent frame expressed in a's frame.
inline Pose2D inverse(const Pose2D& a) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {-(c * a.x + s * a.y), -(-s * a.x + c * a.y), wrapAngle(-a.yaw)};
}

// A pose offset (b in a's frame: compose(inverse(a), b)) at most metres and radians.
inline bool withinOffset(const Pose2D& off, double metres, double radians) {
  return std::hypot(off.x, off.y) <= metres && std::abs(off.yaw) <= radians;
}

}  // namespace fleet_mapping
