#include "fleet_mapping/sim/world_raster.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace fleet_mapping {
namespace sim {

OccupancyRaster rasterizeWorld(const World& world, double resolution, double zmin, double zmax, double margin) {
  Eigen::Vector2d lo = Eigen::Vector2d::Zero(), hi = Eigen::Vector2d::Zero();
  world.boundsXY(lo, hi);
  OccupancyRaster r;
  r.resolution = resolution;
  r.origin = lo - Eigen::Vector2d::Constant(margin);
  r.width = static_cast<int>(std::ceil((hi.x() - lo.x() + 2 * margin) / resolution));
  r.height = static_cast<int>(std::ceil((hi.y() - lo.y() + 2 * margin) / resolution));
  r.occupied.assign(static_cast<size_t>(r.width) * r.height, 0);
  auto centre = [&](int ix, int iy) -> Eigen::Vector2d { return r.origin + resolution * Eigen::Vector2d(ix + 0.5, iy + 0.5); };
  for (const Prism& p : world.prisms) {
    if (p.zmax < zmin || p.zmin > zmax) continue;
    const Eigen::Vector2d e = p.halfExtentXY();
    const int x0 = std::max(0, static_cast<int>((p.center.x() - e.x() - r.origin.x()) / resolution));
    const int y0 = std::max(0, static_cast<int>((p.center.y() - e.y() - r.origin.y()) / resolution));
    const int x1 = std::min(r.width - 1, static_cast<int>((p.center.x() + e.x() - r.origin.x()) / resolution) + 1);
    const int y1 = std::min(r.height - 1, static_cast<int>((p.center.y() + e.y() - r.origin.y()) / resolution) + 1);
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix)
        if (p.containsXY(centre(ix, iy))) r.occupied[static_cast<size_t>(iy) * r.width + ix] = 1;
  }
  if (!world.grid_walls.empty() && zmin <= world.grid_walls.wallHeight()) {
    for (int iy = 0; iy < r.height; ++iy)
      for (int ix = 0; ix < r.width; ++ix)
        if (world.grid_walls.occupiedAt(centre(ix, iy))) r.occupied[static_cast<size_t>(iy) * r.width + ix] = 1;
  }
  return r;
}

cv::Mat drawRaster(const OccupancyRaster& raster) {
  cv::Mat img(raster.height, raster.width, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int iy = 0; iy < raster.height; ++iy)
    for (int ix = 0; ix < raster.width; ++ix)
      if (raster.at(ix, iy)) img.at<cv::Vec3b>(raster.height - 1 - iy, ix) = cv::Vec3b(0, 0, 0);
  return img;
}

void drawTrajectory(cv::Mat& picture, const OccupancyRaster& raster, const std::vector<Pose2D>& poses,
                    const cv::Scalar& colour) {
  auto pixel = [&](const Pose2D& p) {
    return cv::Point(static_cast<int>((p.x - raster.origin.x()) / raster.resolution),
                     raster.height - 1 - static_cast<int>((p.y - raster.origin.y()) / raster.resolution));
  };
  for (size_t i = 1; i < poses.size(); ++i) cv::line(picture, pixel(poses[i - 1]), pixel(poses[i]), colour, 2);
  if (!poses.empty()) cv::circle(picture, pixel(poses.back()), 4, colour, -1);
}

}  // namespace sim
}  // namespace fleet_mapping
