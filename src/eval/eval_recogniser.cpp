// The recogniser on real data (no arguments): the VFH views of ../shared/data/pcd/vfh_views (3 objects x 6
// real views) leave-one-view-out (top-1 accuracy, and how many true matches the threshold accepts) and
// leave-one-object-out (an object never recorded must come out "unknown": the false-positive rate), at the
// library's own threshold (1.5 times the median spacing of its views) and, as comments, at fixed thresholds;
// then table_scene_mug segmented by the organised (stride) and the classic (voxel) pipeline.
#include <cstdio>
#include <algorithm>
#include <filesystem>

#include "fleet_mapping/eval/vfh_views.h"
#include "fleet_mapping/io/pcd_file.h"
#include "fleet_mapping/recognition/segmentation.h"
#include "fleet_mapping/recognition/signature_library.h"

namespace fr = fleet_mapping::recognition;

namespace {

// threshold < 0: each library's own spacing threshold.
void score(const std::vector<fr::View>& views, double fixed, bool print) {
  int top1 = 0, accepted = 0, unseen = 0, false_pos = 0;
  double thr_sum = 0.0;
  for (size_t i = 0; i < views.size(); ++i) {  // leave one view out
    std::vector<fr::View> lib;
    for (size_t j = 0; j < views.size(); ++j)
      if (j != i) lib.push_back(views[j]);
    const double thr = fixed >= 0 ? fixed : fr::spacingThreshold(lib);
    const fr::Match m = fr::matchViews(lib, views[i].vfh, thr, views[i].size);
    top1 += m.object == views[i].object, accepted += m.known && m.object == views[i].object, thr_sum += thr;
    if (print) std::printf("# view %s of %s (%.2f m): nearest %s at %.3f (threshold %.3f)%s\n", views[i].file.c_str(),
                           views[i].object.c_str(), views[i].size, m.object.c_str(), m.distance, thr, m.known ? "" : " unknown");
  }
  std::vector<std::string> objects;
  for (const auto& v : views)
    if (std::find(objects.begin(), objects.end(), v.object) == objects.end()) objects.push_back(v.object);
  for (const auto& o : objects) {  // leave one object out: it was never recorded
    std::vector<fr::View> lib;
    for (const auto& v : views)
      if (v.object != o) lib.push_back(v);
    const double thr = fixed >= 0 ? fixed : fr::spacingThreshold(lib);
    for (const auto& v : views)
      if (v.object == o) {
        const fr::Match m = fr::matchViews(lib, v.vfh, thr, v.size);
        ++unseen, false_pos += m.known;
        if (print) std::printf("# unseen %s: nearest %s at %.3f (threshold %.3f)%s\n", o.c_str(), m.object.c_str(),
                               m.distance, thr, m.known ? " FALSE POSITIVE" : " unknown");
      }
  }
  const double n = static_cast<double>(views.size());
  if (fixed < 0) {
    std::printf("views: %zu count\n", views.size());
    std::printf("loo_top1_accuracy: %.3f ratio\n", top1 / n);
    std::printf("loo_accepted_and_correct: %.3f ratio\n", accepted / n);
    std::printf("loo_threshold_mean: %.3f chi2\n", thr_sum / n);
    std::printf("unseen_object_false_positive_rate: %.3f ratio\n", unseen ? double(false_pos) / unseen : 0.0);
  } else {
    std::printf("# fixed threshold %.2f: top-1 %.3f, accepted and correct %.3f, unseen accepted %d of %d\n", fixed,
                top1 / n, accepted / n, false_pos, unseen);
  }
}

void tableScene(const std::string& path) {
  fleet_mapping::io::XyzCloud c;
  std::string why;
  if (!fleet_mapping::io::loadPcdXyz(path, c, why)) return (void)std::printf("# table scene skipped: %s\n", why.c_str());
  for (const char* mode : {"stride", "voxel"}) {
    fr::SegmentationSettings s;
    s.downsample = mode;
    const fr::Segmentation r = fr::segment({c.width, c.height, c.points}, s);
    std::printf("# table_scene %s: %zu planes, %zu clusters (%s)\n", mode, r.planes.size(), r.clusters.size(), r.status.c_str());
    for (const auto& p : r.planes)
      std::printf("#   plane of %zu points, normal (%.2f, %.2f, %.2f)\n", p.points, p.coefficients[0], p.coefficients[1], p.coefficients[2]);
    for (const auto& cl : r.clusters) {
      Eigen::Vector3f mean = Eigen::Vector3f::Zero();
      for (const auto& p : cl) mean += p;
      mean /= static_cast<float>(cl.size());
      const Eigen::Vector3f e = fr::extentOf(cl);
      std::printf("#   cluster of %zu points at (%.3f, %.3f, %.3f) m, extent %.3f x %.3f x %.3f m\n", cl.size(), mean.x(),
                  mean.y(), mean.z(), e.x(), e.y(), e.z());
    }
  }
}

}  // namespace

int main() {
  const std::string data = std::string(FM_SOURCE_DIR) + "/../shared/data/pcd/";
  if (!std::filesystem::exists(data + "vfh_views")) return std::printf("skipped: no %svfh_views\n", data.c_str()), 0;
  std::vector<std::string> problems;
  const auto views = fleet_mapping::eval::loadVfhViews(data + "vfh_views", &problems);
  for (const auto& p : problems) std::printf("# skipped %s\n", p.c_str());
  score(views, -1.0, true);
  for (const double t : {0.1, 0.15, 0.2, 0.25, 0.3}) score(views, t, false);
  tableScene(data + "pcl_test/table_scene_mug_stereo_textured.pcd");
  return 0;
}
