#pragma once
// Robot footprints as costmap_2d takes them: a polygon in the robot frame (metres), written as
// "[[x, y], [x, y], ...]", padded outwards, with its inscribed and circumscribed radii.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace fleet_mapping {
namespace costmap {

using Polygon = std::vector<Eigen::Vector2d>;

// False (why set) unless the text is a list of at least 3 finite [x, y] pairs.
bool parseFootprint(const std::string& text, Polygon& out, std::string& why);
// Empty when the polygon is usable (>= 3 finite points, not degenerate); else what is wrong.
std::string footprintProblem(const Polygon& p);
// costmap_2d's padding: every point moved outwards by padding along each axis.
Polygon padFootprint(const Polygon& p, double padding);
// A circle of that radius as a 16-gon (costmap_2d's robot_radius).
Polygon circleFootprint(double radius);
double inscribedRadius(const Polygon& p);      // nearest edge to the robot's origin
double circumscribedRadius(const Polygon& p);  // farthest vertex

}  // namespace costmap
}  // namespace fleet_mapping
