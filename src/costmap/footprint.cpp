#include "fleet_mapping/costmap/footprint.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fleet_mapping {
namespace costmap {
namespace {

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

bool parseFootprint(const std::string& text, Polygon& out, std::string& why) {
  // Brackets and commas are separators: "[[x, y], ...]" becomes a list of numbers, taken in pairs.
  std::string flat = text;
  int depth = 0, max_depth = 0;
  for (char& c : flat) {
    if (c == '[') max_depth = std::max(max_depth, ++depth);
    if (c == ']' && --depth < 0) return why = "unbalanced ']' in footprint '" + text + "'", false;
    if (c == '[' || c == ']' || c == ',') c = ' ';
  }
  if (depth != 0 || max_depth != 2) return why = "footprint must be [[x, y], [x, y], ...], got '" + text + "'", false;
  std::istringstream in(flat);
  std::vector<double> v;
  std::string token;
  while (in >> token) {
    char* end = nullptr;
    const double d = std::strtod(token.c_str(), &end);
    if (!end || *end != '\0') return why = "footprint has a value that is not a number: '" + token + "'", false;
    v.push_back(d);
  }
  if (v.size() % 2 != 0) return why = "footprint has an odd number of values", false;
  Polygon p;
  for (size_t i = 0; i + 1 < v.size(); i += 2) p.emplace_back(v[i], v[i + 1]);
  why = footprintProblem(p);
  if (!why.empty()) return false;
  out = p;
  return true;
}

std::string footprintProblem(const Polygon& p) {
  if (p.size() < 3) return "a footprint needs at least 3 points, got " + std::to_string(p.size());
  for (const auto& q : p)
    if (!q.allFinite()) return "footprint point is not finite";
  double area2 = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    area2 += a.x() * b.y() - b.x() * a.y();
  }
  if (std::abs(area2) < 1e-12) return "footprint has no area";
  return "";
}

Polygon padFootprint(const Polygon& p, double padding) {
  Polygon out = p;
  for (auto& q : out) {
    q.x() += (q.x() > 0 ? 1 : q.x() < 0 ? -1 : 0) * padding;
    q.y() += (q.y() > 0 ? 1 : q.y() < 0 ? -1 : 0) * padding;
  }
  return out;
}

Polygon circleFootprint(double radius) {
  Polygon out;
  for (int i = 0; i < 16; ++i) {
    const double a = 2.0 * M_PI * i / 16;
    out.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return out;
}

double inscribedRadius(const Polygon& p) {
  if (p.size() < 3) return 0.0;
  double r = 1e300;
  for (size_t i = 0; i < p.size(); ++i) r = std::min(r, distanceToSegment({0, 0}, p[i], p[(i + 1) % p.size()]));
  return r;
}

double circumscribedRadius(const Polygon& p) {
  double r = 0.0;
  for (const auto& q : p) r = std::max(r, q.norm());
  return r;
}

}  // namespace costmap
}  // namespace fleet_mapping
