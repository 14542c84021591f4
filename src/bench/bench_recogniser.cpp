// Recogniser speed on ../shared/data/pcd/pcl_test/table_scene_mug_stereo_textured.pcd (640x480, no
// arguments): end to end per frame (segmentation, a signature per cluster, a match against the 18 real VFH
// views) and per stage, medians of 30 runs on one core; the organised pipeline (pixel stride) and the classic
// one (VoxelGrid) in the same run.
#include <cstdio>
#include <filesystem>
#include <string>

#include "bench_util.h"
#include "fleet_mapping/io/pcd_file.h"
#include "fleet_mapping/recognition/segmentation.h"
#include "fleet_mapping/recognition/signature_library.h"

namespace fr = fleet_mapping::recognition;
using fm_bench::Clock;
using fm_bench::median;
using fm_bench::msSince;

namespace {

std::vector<fr::View> realViews(const std::string& dir) {
  std::vector<fr::View> views;
  if (!std::filesystem::exists(dir)) return views;
  for (const auto& o : std::filesystem::directory_iterator(dir))
    for (const auto& f : std::filesystem::directory_iterator(o.path())) {
      fleet_mapping::io::XyzCloud c;
      std::string why;
      if (!fleet_mapping::io::loadPcdXyz(f.path().string(), c, why)) continue;
      const auto d = fr::describe(c.points, {});
      if (d.ok) views.push_back({o.path().filename().string(), f.path().string(), d.vfh});
    }
  return views;
}

void bench(const char* name, const fr::Cloud& cloud, const std::vector<fr::View>& views, const std::string& mode) {
  fr::SegmentationSettings s;
  s.downsample = mode;
  const double threshold = fr::spacingThreshold(views);
  std::vector<double> total, filter, down, planes, clusters, normals, vfh, match;
  size_t n_clusters = 0;
  for (int rep = 0; rep < 30; ++rep) {
    const auto t0 = Clock::now();
    const fr::Segmentation r = fr::segment(cloud, s);
    double t_normals = 0, t_vfh = 0, t_match = 0;
    for (const auto& c : r.clusters) {
      Eigen::Vector3f lo = c.front(), hi = lo;
      for (const auto& p : c) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
      if ((hi - lo).maxCoeff() > fr::DescriptorSettings{}.max_object_size) continue;  // as recogniseFrame
      const fr::Description d = fr::describe(c, {});
      t_normals += d.normals_ms, t_vfh += d.vfh_ms;
      const auto t1 = Clock::now();
      if (d.ok) fr::matchViews(views, d.vfh, threshold);
      t_match += msSince(t1);
    }
    total.push_back(msSince(t0));
    filter.push_back(r.times.filter_ms), down.push_back(r.times.downsample_ms), planes.push_back(r.times.planes_ms);
    clusters.push_back(r.times.clusters_ms), normals.push_back(t_normals), vfh.push_back(t_vfh), match.push_back(t_match);
    n_clusters = r.clusters.size();
  }
  std::printf("%s_end_to_end_ms_median: %.2f ms\n", name, median(total));
  std::printf("%s_filter_ms_median: %.2f ms\n", name, median(filter));
  std::printf("%s_downsample_ms_median: %.2f ms\n", name, median(down));
  std::printf("%s_planes_ms_median: %.2f ms\n", name, median(planes));
  std::printf("%s_clusters_ms_median: %.2f ms\n", name, median(clusters));
  std::printf("%s_normals_ms_median: %.2f ms\n", name, median(normals));
  std::printf("%s_vfh_ms_median: %.2f ms\n", name, median(vfh));
  std::printf("%s_match_ms_median: %.3f ms\n", name, median(match));
  std::printf("%s_clusters: %zu count\n", name, n_clusters);
}

}  // namespace

int main() {
  const std::string data = std::string(FM_SOURCE_DIR) + "/../shared/data/pcd/";
  fleet_mapping::io::XyzCloud c;
  std::string why;
  if (!fleet_mapping::io::loadPcdXyz(data + "pcl_test/table_scene_mug_stereo_textured.pcd", c, why))
    return std::printf("skipped: %s\n", why.c_str()), 0;
  const fr::Cloud cloud{c.width, c.height, c.points};
  const auto views = realViews(data + "vfh_views");
  std::printf("# %dx%d cloud, %zu library views\n", c.width, c.height, views.size());
  bench("organised_stride", cloud, views, "stride");
  bench("classic_voxel", cloud, views, "voxel");
  return 0;
}
