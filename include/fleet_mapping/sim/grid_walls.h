#pragma once
// Walls given as an occupancy bitmap (e.g. a map_server image), extruded from the floor to a height.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

namespace fleet_mapping {
namespace sim {

class GridWalls {
 public:
  GridWalls() = default;
  // occupied: row-major, row 0 at the bottom (lowest y); origin is the corner of cell (0, 0), metres.
  GridWalls(int width, int height, double resolution, const Eigen::Vector2d& origin, double wall_height,
            std::vector<uint8_t> occupied);

  bool empty() const { return width_ == 0 || height_ == 0; }
  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  const Eigen::Vector2d& origin() const { return origin_; }
  double wallHeight() const { return wall_height_; }
  bool occupiedCell(int ix, int iy) const;
  bool occupiedAt(const Eigen::Vector2d& p) const;

  // Visits the runs [t0, t1] of occupied cells along o + t*d (d a unit 2D vector) up to max_t, nearest
  // first; the visitor returns false to stop.
  void visitRuns(const Eigen::Vector2d& o, const Eigen::Vector2d& d, double max_t,
                 const std::function<bool(double, double)>& visit) const;

  // First hit of the 3D ray o + t*d (any scale of d), t in [0, max_t].
  bool intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_t, double& t_hit) const;

 private:
  int width_ = 0, height_ = 0;
  double resolution_ = 0.05;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double wall_height_ = 2.5;
  std::vector<uint8_t> occupied_;
};

}  // namespace sim
}  // namespace fleet_mapping
