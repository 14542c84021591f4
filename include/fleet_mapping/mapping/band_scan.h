#pragma once
// The thesis' band scan: every point between the floor clearance and the robot's height, superimposed into
// one 2D scan around the sensor (so a table the robot cannot pass under is one obstacle), plus how far the
// floor was seen per bearing (free-space evidence). Map (or odom) frame, metres.
#include <Eigen/Geometry>
#include <vector>

#include "fleet_mapping/common/point_view.h"
#include "fleet_mapping/mapping/mapper_settings.h"

namespace fleet_mapping {
namespace mapping {

struct BandScan {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // sensor position
  double angle0 = -M_PI;                              // bearing of the start of bin 0
  double step = 0.0;                                  // bin width (rad)
  std::vector<float> hit;    // horizontal range to the nearest obstacle point per bin (+inf: none)
  std::vector<Eigen::Vector2f> hit_xy;  // that point itself (same frame as origin)
  std::vector<float> floor;  // horizontal range to the farthest floor point per bin (0: none)
  size_t obstacle_points = 0, floor_points = 0, invalid_points = 0;

  double bearing(size_t bin) const { return angle0 + (bin + 0.5) * step; }
  // The point at range r along a bin's bearing.
  Eigen::Vector2d along(size_t bin, double r) const;
  // Obstacle endpoints within max_range (for matching and display).
  std::vector<Eigen::Vector2d> hitPoints(double max_range) const;
  // The same scan seen through a 2D rigid transform (rotation about the frame origin, then translation).
  BandScan transformed(double dx, double dy, double dtheta) const;
};

// Bins the cloud (sensor frame) seen from frame_T_sensor; heights are z in that frame (floor at z = 0).
BandScan buildBandScan(const PointView& cloud, const Eigen::Isometry3d& frame_T_sensor, const MapperSettings& s);

}  // namespace mapping
}  // namespace fleet_mapping
