#include "fleet_mapping/recognition/segmentation.h"

#include <pcl/filters/extract_indices.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace fleet_mapping {
namespace recognition {
namespace {

using PointCloud = pcl::PointCloud<pcl::PointXYZ>;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

bool inRange(const Eigen::Vector3f& p, const SegmentationSettings& s) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()) && p.z() >= s.z_min && p.z() <= s.z_max;
}

// Finite points in depth range; with a stride, only every stride-th pixel of every stride-th row.
PointCloud::Ptr filtered(const Cloud& c, const SegmentationSettings& s, int stride, size_t& finite) {
  auto out = PointCloud::Ptr(new PointCloud);
  const int w = std::max(1, c.width), h = c.height > 1 ? c.height : 1;
  const int step = h > 1 ? stride : 1;
  out->reserve(c.points.size() / (step * step) + 1);
  finite = 0;
  for (int v = 0; v < h; v += step)
    for (int u = 0; u < (h > 1 ? w : static_cast<int>(c.points.size())); u += step) {
      const Eigen::Vector3f& p = c.points[static_cast<size_t>(v) * w + u];
      if (inRange(p, s)) out->push_back(pcl::PointXYZ(p.x(), p.y(), p.z())), ++finite;
    }
  return out;
}

// Removes dominant planes in place until keep_fraction of the points remain or no plane is big enough.
std::vector<Plane> removePlanes(PointCloud::Ptr& cloud, const SegmentationSettings& s) {
  std::vector<Plane> planes;
  const size_t start = cloud->size();
  pcl::SACSegmentation<pcl::PointXYZ> sac;
  sac.setOptimizeCoefficients(true);
  sac.setModelType(pcl::SACMODEL_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setDistanceThreshold(s.plane_distance);
  sac.setMaxIterations(s.plane_iterations);
  while (cloud->size() > s.keep_fraction * start && cloud->size() >= static_cast<size_t>(s.min_plane_points)) {
    pcl::PointIndices::Ptr inliers(new pcl::PointIndices);
    pcl::ModelCoefficients coeffs;
    sac.setInputCloud(cloud);
    sac.segment(*inliers, coeffs);
    if (inliers->indices.size() < static_cast<size_t>(s.min_plane_points) || coeffs.values.size() != 4) break;
    planes.push_back({Eigen::Vector4f(coeffs.values[0], coeffs.values[1], coeffs.values[2], coeffs.values[3]), inliers->indices.size()});
    pcl::ExtractIndices<pcl::PointXYZ> extract;
    extract.setInputCloud(cloud);
    extract.setIndices(inliers);
    extract.setNegative(true);
    auto rest = PointCloud::Ptr(new PointCloud);
    extract.filter(*rest);
    cloud = rest;
  }
  return planes;
}

std::vector<std::vector<Eigen::Vector3f>> clustersOf(const PointCloud::Ptr& cloud, const SegmentationSettings& s) {
  std::vector<std::vector<Eigen::Vector3f>> out;
  if (cloud->empty()) return out;
  auto tree = pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(cloud);
  std::vector<pcl::PointIndices> found;
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(s.cluster_tolerance);
  ec.setMinClusterSize(s.min_cluster_points);
  ec.setMaxClusterSize(s.max_cluster_points);
  ec.setSearchMethod(tree);
  ec.setInputCloud(cloud);
  ec.extract(found);
  for (const auto& idx : found) {  // PCL returns them largest first
    out.emplace_back();
    for (int i : idx.indices) out.back().push_back((*cloud)[i].getVector3fMap());
  }
  return out;
}

}  // namespace

Segmentation segment(const Cloud& c, const SegmentationSettings& s) {
  Segmentation r;
  if (c.points.empty()) return r.status = "empty cloud", r;
  const bool organised = c.height > 1 && static_cast<size_t>(c.width) * c.height == c.points.size();
  const bool stride = s.downsample == "stride" && organised;
  auto t0 = Clock::now();
  PointCloud::Ptr cloud = filtered(c, s, stride ? s.pixel_stride : 1, r.finite_points);
  r.times.filter_ms = msSince(t0);
  if (cloud->empty()) return r.status = "no finite points between z_min and z_max", r;
  t0 = Clock::now();
  if (!stride) {  // a voxel grid: the classic pipeline, and the one for unorganised clouds
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    grid.setInputCloud(cloud);
    grid.setLeafSize(s.leaf_size, s.leaf_size, s.leaf_size);
    auto down = PointCloud::Ptr(new PointCloud);
    grid.filter(*down);
    cloud = down;
  }
  r.times.downsample_ms = msSince(t0);
  r.kept_points = cloud->size();
  t0 = Clock::now();
  r.planes = removePlanes(cloud, s);
  r.times.planes_ms = msSince(t0);
  t0 = Clock::now();
  r.clusters = clustersOf(cloud, s);
  r.times.clusters_ms = msSince(t0);
  r.status = r.clusters.empty() ? "no object-sized clusters" : "ok";
  return r;
}

}  // namespace recognition
}  // namespace fleet_mapping
