#include "fleet_mapping/recognition/vfh_descriptor.h"

#include <pcl/features/normal_3d.h>
#include <pcl/features/vfh.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <cmath>

#include "fleet_mapping/common/stopwatch.h"

namespace fleet_mapping {
namespace recognition {
namespace {

// Points with too few neighbours get a NaN normal; one of them makes VFH's mean normal NaN and throws every
// angle into one bin (same view, consecutive frames: chi-square 1.5 instead of 0.01). Drop them.
size_t dropUndefinedNormals(pcl::PointCloud<pcl::PointXYZ>& cloud, pcl::PointCloud<pcl::Normal>& normals) {
  const size_t before = cloud.size();
  size_t kept = 0;
  for (size_t i = 0; i < cloud.size(); ++i) {
    const auto& n = normals[i];
    if (!std::isfinite(n.normal_x) || !std::isfinite(n.normal_y) || !std::isfinite(n.normal_z)) continue;
    cloud[kept] = cloud[i], normals[kept] = n, ++kept;
  }
  cloud.resize(kept), normals.resize(kept);
  cloud.width = normals.width = static_cast<uint32_t>(kept), cloud.height = normals.height = 1;
  return before - kept;
}

}  // namespace

Description describe(const std::vector<Eigen::Vector3f>& cluster, const DescriptorSettings& s) {
  Description d;
  auto cloud = pcl::PointCloud<pcl::PointXYZ>::Ptr(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : cluster)
    if (p.allFinite()) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  if (cloud->size() < 10) return d.why = "too few points for a signature (" + std::to_string(cloud->size()) + ")", d;
  auto t0 = SteadyClock::now();
  auto tree = pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>);
  auto normals = pcl::PointCloud<pcl::Normal>::Ptr(new pcl::PointCloud<pcl::Normal>);
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(cloud);
  ne.setSearchMethod(tree);
  ne.setRadiusSearch(s.normal_radius);
  ne.setViewPoint(0.0f, 0.0f, 0.0f);
  ne.compute(*normals);
  const bool dropped = dropUndefinedNormals(*cloud, *normals) > 0;
  d.normals_ms = msSince(t0);
  if (cloud->size() < 10) return d.why = "too few points with a normal (" + std::to_string(cloud->size()) + ")", d;
  if (dropped) tree->setInputCloud(cloud);
  t0 = SteadyClock::now();
  pcl::VFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> vfh;
  pcl::PointCloud<pcl::VFHSignature308> out;
  vfh.setInputCloud(cloud);
  vfh.setInputNormals(normals);
  vfh.setSearchMethod(tree);
  vfh.compute(out);
  d.vfh_ms = msSince(t0);
  if (out.size() != 1) return d.why = "VFH produced no histogram", d;
  double sum = 0.0;
  for (int k = 0; k < kVfhBins; ++k) sum += std::isfinite(out[0].histogram[k]) ? out[0].histogram[k] : 0.0f;
  if (!(sum > 0.0)) return d.why = "empty VFH histogram (normals undefined)", d;
  for (int k = 0; k < kVfhBins; ++k)
    d.vfh[k] = std::isfinite(out[0].histogram[k]) ? static_cast<float>(out[0].histogram[k] / sum) : 0.0f;
  d.ok = true;
  return d;
}

double signatureDistance(const Signature& a, const Signature& b) {
  double chi2 = 0.0;
  for (int k = 0; k < kVfhBins; ++k) {
    const double s = static_cast<double>(a[k]) + b[k];
    if (s > 0.0) chi2 += (static_cast<double>(a[k]) - b[k]) * (static_cast<double>(a[k]) - b[k]) / s;
  }
  return chi2;
}

}  // namespace recognition
}  // namespace fleet_mapping
