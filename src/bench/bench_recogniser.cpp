// Recogniser speed on ../shared/data/pcd/pcl_test/table_scene_mug_stereo_textured.pcd (640x480, no
// arguments): end to end per frame (recogniseFrame: segmentation, a signature per cluster, a match against a
// library of the 18 real VFH views) and per stage, medians of 30 runs on one core; the organised pipeline
// (pixel stride) and the classic one (VoxelGrid) in the same run; then the nearest-view search against
// libraries of 18, 1000 and 10000 views.
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <unistd.h>

#include "bench_util.h"
#include "fleet_mapping/eval/vfh_views.h"
#include "fleet_mapping/common/stopwatch.h"
#include "fleet_mapping/io/pcd_file.h"
#include "fleet_mapping/recognition/recogniser.h"

namespace fr = fleet_mapping::recognition;
using fm_bench::median;

namespace {

void bench(const char* name, const fr::Cloud& cloud, const fr::SignatureLibrary& library, const std::string& mode) {
  fr::SegmentationSettings s;
  s.downsample = mode;
  std::vector<double> total, filter, down, planes, clusters, normals, vfh, match;
  size_t n_clusters = 0;
  for (int rep = 0; rep < 30; ++rep) {
    const fr::FrameResult r = fr::recogniseFrame(cloud, s, {}, library);
    total.push_back(r.total_ms), filter.push_back(r.times.filter_ms), down.push_back(r.times.downsample_ms);
    planes.push_back(r.times.planes_ms), clusters.push_back(r.times.clusters_ms), normals.push_back(r.normals_ms);
    vfh.push_back(r.vfh_ms), match.push_back(r.match_ms);
    n_clusters = r.detections.size();
  }
  std::printf("%s_end_to_end_ms_median: %.2f ms\n", name, median(total));
  std::printf("%s_filter_ms_median: %.2f ms\n", name, median(filter));
  std::printf("%s_downsample_ms_median: %.2f ms\n", name, median(down));
  std::printf("%s_planes_ms_median: %.2f ms\n", name, median(planes));
  std::printf("%s_clusters_ms_median: %.2f ms\n", name, median(clusters));
  std::printf("%s_normals_ms_median: %.2f ms\n", name, median(normals));
  std::printf("%s_vfh_ms_median: %.2f ms\n", name, median(vfh));
  std::printf("%s_match_ms_median: %.3f ms\n", name, median(match));
  std::printf("%s_described_clusters: %zu count\n", name, n_clusters);  // objects (not furniture) with a signature
}

// Nearest-view search as the library grows: the 18 real views, each copied with 1 % noise per bin to make
// n views; median of 200 queries. The search is a linear scan (no index): this says when one would pay.
void benchLibrarySize(const std::vector<fr::View>& real) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> jitter(0.99f, 1.01f);
  for (const size_t n : {18u, 1000u, 10000u}) {
    std::vector<fr::View> views;
    for (size_t k = 0; k < n; ++k) {
      fr::View v = real[k % real.size()];
      if (k >= real.size())
        for (auto& b : v.vfh) b *= jitter(rng);
      views.push_back(v);
    }
    std::vector<double> ms;
    volatile double sink = 0.0;  // keeps the search from being optimised away
    for (int q = 0; q < 200; ++q) {
      const auto t0 = fleet_mapping::SteadyClock::now();
      const fr::Match m = fr::matchViews(views, real[q % real.size()].vfh, 0.2, real[q % real.size()].size);
      ms.push_back(fleet_mapping::msSince(t0));
      sink = sink + m.distance;
    }
    std::printf("match_ms_median_%zu_views: %.3f ms\n", n, median(ms));
  }
}

}  // namespace

int main() {
  const std::string data = std::string(FM_SOURCE_DIR) + "/../shared/data/pcd/";
  fleet_mapping::io::XyzCloud c;
  std::string why;
  if (!fleet_mapping::io::loadPcdXyz(data + "pcl_test/table_scene_mug_stereo_textured.pcd", c, why))
    return std::printf("skipped: %s\n", why.c_str()), 0;
  const fr::Cloud cloud{c.width, c.height, c.points};
  // The library on disk, as the node has it (a scratch folder, removed at the end).
  const auto dir = std::filesystem::temp_directory_path() / ("bench_recogniser_" + std::to_string(::getpid()));
  {
    fr::SignatureLibrary library(dir.string());
    for (const auto& v : fleet_mapping::eval::loadVfhViews(data + "vfh_views")) library.add(v.object, v.vfh, v.size, why);
    std::printf("# %dx%d cloud, %zu library views\n", c.width, c.height, library.views().size());
    bench("organised_stride", cloud, library, "stride");
    bench("classic_voxel", cloud, library, "voxel");
    benchLibrarySize(library.views());
  }
  std::filesystem::remove_all(dir);
  return 0;
}
