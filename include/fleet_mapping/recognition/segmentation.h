#pragma once
// Objects out of a depth cloud, no colour: NaN and depth pass-through, downsampling (pixel stride on an
// organised cloud, or a voxel grid), dominant planes removed by RANSAC until a share of the points remains,
// the rest split into Euclidean clusters (over the sample grid when organised, by kd-tree otherwise). Plain data in and out; PCL stays in the .cpp.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "fleet_mapping/recognition/recogniser_settings.h"

namespace fleet_mapping {
namespace recognition {

struct Cloud {
  int width = 0, height = 1;  // height > 1: organised, row-major
  std::vector<Eigen::Vector3f> points;  // camera optical frame, metres; NaN = no return
};

struct Plane {
  Eigen::Vector4f coefficients = Eigen::Vector4f::Zero();  // n . p + d = 0, |n| = 1
  size_t points = 0;
};

struct StageTimes {
  double filter_ms = 0, downsample_ms = 0, planes_ms = 0, clusters_ms = 0;
};

struct Segmentation {
  std::vector<std::vector<Eigen::Vector3f>> clusters;  // largest first
  std::vector<Plane> planes;
  size_t finite_points = 0, kept_points = 0;  // after the pass-through; after downsampling
  StageTimes times;
  std::string status;  // "ok", or why nothing came out (empty, all NaN, nothing in range)
};

Segmentation segment(const Cloud& cloud, const SegmentationSettings& s);

// The axis-aligned size of the finite points (zero when there are none): a cluster's or a view's extent.
Eigen::Vector3f extentOf(const std::vector<Eigen::Vector3f>& points);

}  // namespace recognition
}  // namespace fleet_mapping
