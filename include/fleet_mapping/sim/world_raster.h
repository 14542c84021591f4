#pragma once
// The world as a ground-truth 2D occupancy raster (what a perfect mapper would produce for a height band),
// and a top-down picture of it with trajectories drawn on.
#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "fleet_mapping/common/pose2d.h"
#include "fleet_mapping/sim/world.h"

namespace fleet_mapping {
namespace sim {

struct OccupancyRaster {
  int width = 0, height = 0;
  double resolution = 0.05;                          // m per cell
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // corner of cell (0, 0), world frame
  std::vector<uint8_t> occupied;                     // row-major, row 0 at the lowest y
  bool at(int ix, int iy) const { return occupied[static_cast<size_t>(iy) * width + ix] != 0; }
};

// Cells whose centre lies in something that reaches into the band [zmin, zmax] (metres above the floor).
OccupancyRaster rasterizeWorld(const World& world, double resolution, double zmin, double zmax, double margin = 0.5);

// Free = white, occupied = black; north (+y) up. One pixel per cell.
cv::Mat drawRaster(const OccupancyRaster& raster);
// Draws a trajectory (world frame) in BGR colour onto a picture made by drawRaster.
void drawTrajectory(cv::Mat& picture, const OccupancyRaster& raster, const std::vector<Pose2D>& poses,
                    const cv::Scalar& colour);

}  // namespace sim
}  // namespace fleet_mapping
