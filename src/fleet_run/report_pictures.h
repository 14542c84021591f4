#pragma once
// The report's pictures (private to fleet_run: OpenCV stays out of the public headers).
#include <opencv2/core.hpp>

#include <string>

#include "fleet_mapping/common/occupancy_grid.h"
#include "fleet_mapping/common/pose2d.h"
#include "fleet_mapping/fleet_run/run_log.h"

namespace fleet_mapping {
namespace fleet_run {

cv::Scalar robotColour(size_t index);  // BGR, by the robot's order in the log
int shrinkFactor(const GridGeometry& g, int max_side);  // cells per pixel to fit max_side; < -1: pixels per cell
cv::Mat mapImage(const OccupancyGridData& g, int k);
cv::Mat mergedWithPaths(const OccupancyGridData& merged, const Pose2D& world_T_merged, const RunLog& log, int k);
void writePicture(const std::string& path, const cv::Mat& img);
void writeCoverage(const RunLog& log, const std::string& path);

}  // namespace fleet_run
}  // namespace fleet_mapping
