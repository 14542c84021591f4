#pragma once
// Grids as the merger sees them: checked, cropped to what is known, at one resolution, and as 8-bit images
// (cell (x, y) is pixel (col x, row y): rows run along +y, the same for every grid, so rigid stays rigid).
#include <opencv2/core.hpp>
#include <string>

#include "fleet_mapping/common/occupancy_grid.h"

namespace fleet_mapping {
namespace merging {

constexpr uint8_t kUnknownCell = 255;  // in cell images; 0..100 is the occupancy

// Why a grid cannot be merged ("" when it can): empty, data.size() != width * height, bad resolution or
// origin, nothing known.
std::string gridProblem(const OccupancyGridData& g);

// The bounding box of the known cells plus `padding` cells of unknown (may reach beyond the grid), with
// the origin moved so every kept cell stays where it was in the grid's frame.
OccupancyGridData cropToKnown(const OccupancyGridData& g, int padding);

// The same area at another resolution: the nearest cell, but at 2x coarser or more max-pooled first (a wall
// thinner than the new cells stays a wall).
OccupancyGridData resampled(const OccupancyGridData& g, double resolution);

// factor x factor blocks -> one cell: the largest known value (a wall anywhere in the block is a wall),
// unknown when the block is all unknown. Same origin; factor 1 returns the grid.
OccupancyGridData maxPooled(const OccupancyGridData& g, int factor);

// CV_8U, 0..100 occupancy, kUnknownCell unknown.
cv::Mat cellImage(const OccupancyGridData& g);
OccupancyGridData gridFromCellImage(const cv::Mat& cells, double resolution, const Eigen::Vector2d& origin);

// What ORB looks at: walls black, unknown grey, free white, lightly blurred.
cv::Mat featureImage(const cv::Mat& cells, int occupied_threshold);

}  // namespace merging
}  // namespace fleet_mapping
