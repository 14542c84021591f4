#include "fleet_mapping/recognition/segmentation.h"

#include <pcl/filters/extract_indices.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "fleet_mapping/common/stopwatch.h"

namespace fleet_mapping {
namespace recognition {
namespace {

using PointCloud = pcl::PointCloud<pcl::PointXYZ>;

bool inRange(const Eigen::Vector3f& p, const SegmentationSettings& s) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()) && p.z() >= s.z_min && p.z() <= s.z_max;
}

// A point's exact bits: points keep them through PCL's copies, so they find their sample cell again.
uint64_t keyOf(const pcl::PointXYZ& p) {
  uint32_t b[3];
  std::memcpy(&b[0], &p.x, 4), std::memcpy(&b[1], &p.y, 4), std::memcpy(&b[2], &p.z, 4);
  return (static_cast<uint64_t>(b[0]) * 0x9E3779B97F4A7C15ull) ^ (static_cast<uint64_t>(b[1]) << 21) ^ b[2];
}

// The organised sample grid: which kept point (by its bits) sits in which cell.
struct SampleGrid {
  int width = 0, height = 0;
  std::unordered_map<uint64_t, int> cell_of;
};

// Finite points in depth range; with a stride, only every stride-th pixel of every stride-th row.
PointCloud::Ptr filtered(const Cloud& c, const SegmentationSettings& s, int stride, size_t& finite, SampleGrid* grid = nullptr) {
  auto out = PointCloud::Ptr(new PointCloud);
  const int w = std::max(1, c.width), h = c.height > 1 ? c.height : 1;
  const int step = h > 1 ? stride : 1;
  out->reserve(c.points.size() / (step * step) + 1);
  finite = 0;
  if (grid) grid->width = (w + step - 1) / step, grid->height = (h + step - 1) / step;
  for (int v = 0; v < h; v += step)
    for (int u = 0; u < (h > 1 ? w : static_cast<int>(c.points.size())); u += step) {
      const Eigen::Vector3f& p = c.points[static_cast<size_t>(v) * w + u];
      if (!inRange(p, s)) continue;
      out->push_back(pcl::PointXYZ(p.x(), p.y(), p.z())), ++finite;
      if (grid) grid->cell_of[keyOf(out->back())] = (v / step) * grid->width + u / step;
    }
  return out;
}

// The 5..95 % range of values: a patch also holds stray strips where its plane cuts other surfaces.
float spread(std::vector<float>& v) {
  if (v.empty()) return 0.0f;
  const size_t lo = v.size() / 20, hi = v.size() - 1 - v.size() / 20;
  std::nth_element(v.begin(), v.begin() + lo, v.end());
  const float a = v[lo];
  std::nth_element(v.begin(), v.begin() + hi, v.end());
  return v[hi] - a;
}

// In-plane extents (smaller, larger) of the inliers' largest connected patch (most points; the inliers
// rasterised on the plane in kPatchCell cells, 8-connected). A plane's inliers also include far pieces of
// other surfaces that happen to lie on it (a crate's face and a bin's strip 0.6 m apart): not one wall.
constexpr float kPatchCell = 0.05f;

Eigen::Vector2f largestPatch(const PointCloud& cloud, const std::vector<int>& inliers, const Eigen::Vector3f& n) {
  const Eigen::Vector3f e = std::abs(n.y()) < 0.9f ? Eigen::Vector3f::UnitY() : Eigen::Vector3f::UnitX();
  const Eigen::Vector3f u = n.cross(e).normalized(), v = n.cross(u);
  auto key = [](int a, int b) { return (static_cast<int64_t>(a) << 32) ^ static_cast<uint32_t>(b); };
  std::vector<Eigen::Vector2f> at(inliers.size());
  std::vector<int64_t> cell_of(inliers.size());
  std::unordered_map<int64_t, int> label;  // cell -> patch (-1 until labelled)
  for (size_t k = 0; k < inliers.size(); ++k) {
    const Eigen::Vector3f p = cloud[inliers[k]].getVector3fMap();
    at[k] = Eigen::Vector2f(p.dot(u), p.dot(v));
    cell_of[k] = key(static_cast<int>(std::floor(at[k].x() / kPatchCell)), static_cast<int>(std::floor(at[k].y() / kPatchCell)));
    label.emplace(cell_of[k], -1);
  }
  int patches = 0;
  std::vector<int64_t> stack;
  for (auto& start : label) {
    if (start.second >= 0) continue;
    start.second = patches;
    stack.assign(1, start.first);
    while (!stack.empty()) {
      const int64_t c = stack.back();
      stack.pop_back();
      const int cu = static_cast<int>(c >> 32), cv = static_cast<int>(static_cast<uint32_t>(c));
      for (int du = -1; du <= 1; ++du)
        for (int dv = -1; dv <= 1; ++dv) {
          const auto it = label.find(key(cu + du, cv + dv));
          if (it != label.end() && it->second < 0) it->second = patches, stack.push_back(it->first);
        }
    }
    ++patches;
  }
  std::vector<int> count(patches, 0);
  for (const int64_t c : cell_of) ++count[label[c]];
  const int best = static_cast<int>(std::max_element(count.begin(), count.end()) - count.begin());
  std::vector<float> along_u, along_v;
  for (size_t k = 0; k < at.size(); ++k)
    if (label[cell_of[k]] == best) along_u.push_back(at[k].x()), along_v.push_back(at[k].y());
  const float a = spread(along_u), b = spread(along_v);
  return Eigen::Vector2f(std::min(a, b), std::max(a, b));
}

// Tables and floors (normal within 35 deg of the camera's up, -y) must be min_plane_size wide both ways;
// walls and other planes also min_wall_size long (the largest connected patch). Smaller is an object's side.
bool planeSized(const PointCloud& cloud, const std::vector<int>& inliers, const Eigen::Vector4f& plane,
                const SegmentationSettings& s) {
  const Eigen::Vector2f size = largestPatch(cloud, inliers, plane.head<3>().normalized());
  const bool support = std::abs(plane[1]) >= std::cos(35.0 * M_PI / 180.0);
  return size.x() >= s.min_plane_size && (support || size.y() >= s.min_wall_size);
}

// The cloud without the inliers (or only them, with negative false).
PointCloud::Ptr split(const PointCloud::Ptr& cloud, const pcl::PointIndices::Ptr& inliers, bool negative) {
  pcl::ExtractIndices<pcl::PointXYZ> extract;
  extract.setInputCloud(cloud);
  extract.setIndices(inliers);
  extract.setNegative(negative);
  auto out = PointCloud::Ptr(new PointCloud);
  extract.filter(*out);
  return out;
}

// The points farther than distance from every plane. A set-aside object side includes the strip of floor
// along its own plane's line; the floor found later must take that strip too.
PointCloud::Ptr withoutPlanes(const PointCloud::Ptr& cloud, const std::vector<Plane>& planes, double distance) {
  auto out = PointCloud::Ptr(new PointCloud);
  out->reserve(cloud->size());
  for (const auto& p : *cloud) {
    const Eigen::Vector4f h(p.x, p.y, p.z, 1.0f);
    if (std::none_of(planes.begin(), planes.end(), [&](const Plane& pl) { return std::abs(pl.coefficients.dot(h)) <= distance; }))
      out->push_back(p);
  }
  return out;
}

// Removes dominant planes in place until keep_fraction of the points remain or no plane is big enough. A
// planar set too small to be a table, floor or wall (an object's flat side) is set aside, not removed, and
// the search goes on without it; a few attempts at most.
std::vector<Plane> removePlanes(PointCloud::Ptr& cloud, const SegmentationSettings& s) {
  std::vector<Plane> planes;
  const size_t start = cloud->size();
  auto aside = PointCloud::Ptr(new PointCloud);
  pcl::SACSegmentation<pcl::PointXYZ> sac;
  sac.setOptimizeCoefficients(true);
  sac.setModelType(pcl::SACMODEL_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setDistanceThreshold(s.plane_distance);
  sac.setMaxIterations(s.plane_iterations);
  for (int attempt = 0; attempt < 6; ++attempt) {
    if (cloud->size() + aside->size() <= s.keep_fraction * start || cloud->size() < static_cast<size_t>(s.min_plane_points)) break;
    pcl::PointIndices::Ptr inliers(new pcl::PointIndices);
    pcl::ModelCoefficients coeffs;
    sac.setInputCloud(cloud);
    sac.segment(*inliers, coeffs);
    if (inliers->indices.size() < static_cast<size_t>(s.min_plane_points) || coeffs.values.size() != 4) break;
    const Eigen::Vector4f plane(coeffs.values[0], coeffs.values[1], coeffs.values[2], coeffs.values[3]);
    if (planeSized(*cloud, inliers->indices, plane, s))
      planes.push_back({plane, inliers->indices.size()});
    else
      *aside += *split(cloud, inliers, false);  // an object's side: back for clustering
    cloud = split(cloud, inliers, true);
  }
  *cloud += *withoutPlanes(aside, planes, s.plane_distance);
  return planes;
}

// Clusters over the sample grid: neighbouring cells (8-connected, and two cells away to bridge a missing
// sample) within the tolerance in 3D. Linear in the samples, where a kd-tree search is not.
std::vector<std::vector<Eigen::Vector3f>> organisedClusters(const PointCloud& cloud, const SampleGrid& g,
                                                          const SegmentationSettings& s) {
  std::vector<int> at(static_cast<size_t>(g.width) * g.height, -1);  // cell -> point
  for (size_t i = 0; i < cloud.size(); ++i) {
    const auto it = g.cell_of.find(keyOf(cloud[i]));
    if (it != g.cell_of.end()) at[it->second] = static_cast<int>(i);
  }
  const float tol2 = static_cast<float>(s.cluster_tolerance * s.cluster_tolerance);
  std::vector<char> done(at.size(), 0);
  std::vector<std::vector<Eigen::Vector3f>> out;
  std::vector<int> stack;
  for (size_t start = 0; start < at.size(); ++start) {
    if (at[start] < 0 || done[start]) continue;
    std::vector<Eigen::Vector3f> cluster;
    stack.assign(1, static_cast<int>(start));
    done[start] = 1;
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      const Eigen::Vector3f p = cloud[at[c]].getVector3fMap();
      cluster.push_back(p);
      const int cx = c % g.width, cy = c / g.width;
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
          const int x = cx + dx, y = cy + dy, n = y * g.width + x;
          if ((dx == 0 && dy == 0) || x < 0 || y < 0 || x >= g.width || y >= g.height || at[n] < 0 || done[n]) continue;
          if ((cloud[at[n]].getVector3fMap() - p).squaredNorm() > tol2) continue;
          done[n] = 1;
          stack.push_back(n);
        }
    }
    if (cluster.size() >= static_cast<size_t>(s.min_cluster_points) && cluster.size() <= static_cast<size_t>(s.max_cluster_points))
      out.push_back(std::move(cluster));
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return out;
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
  auto t0 = SteadyClock::now();
  SampleGrid grid;
  PointCloud::Ptr cloud = filtered(c, s, stride ? s.pixel_stride : 1, r.finite_points, stride ? &grid : nullptr);
  r.times.filter_ms = msSince(t0);
  if (cloud->empty()) return r.status = "no finite points between z_min and z_max", r;
  t0 = SteadyClock::now();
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
  t0 = SteadyClock::now();
  r.planes = removePlanes(cloud, s);
  r.times.planes_ms = msSince(t0);
  t0 = SteadyClock::now();
  r.clusters = stride ? organisedClusters(*cloud, grid, s) : clustersOf(cloud, s);
  r.times.clusters_ms = msSince(t0);
  r.status = r.clusters.empty() ? "no object-sized clusters" : "ok";
  return r;
}

Eigen::Vector3f extentOf(const std::vector<Eigen::Vector3f>& points) {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(INFINITY), hi = -lo;
  for (const auto& p : points)
    if (p.allFinite()) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  return (hi.array() >= lo.array()).all() ? Eigen::Vector3f(hi - lo) : Eigen::Vector3f::Zero();
}

}  // namespace recognition
}  // namespace fleet_mapping
