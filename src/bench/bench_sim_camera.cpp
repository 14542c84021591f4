// Frames per second of the simulated depth camera at 640x480 on one core, in the demo office world
// and (when ../shared/data is there) in the Willow Garage map extruded to walls. The per-ray renderer
// is the baseline, measured in the same run.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <vector>

#include "bench_util.h"
#include "fleet_mapping/sim/depth_camera.h"
#include "fleet_mapping/sim/world_loader.h"

namespace fm = fleet_mapping;
using fm_bench::Clock;

namespace {

Eigen::Isometry3d cameraAt(double x, double y, double yaw) {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(x, y, 0.0);
  base.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
  mount.translation() = Eigen::Vector3d(0.4, 0.0, 0.2);
  mount.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // optical: z forward, x right, y down
  return base * mount;
}

// Median milliseconds per frame over the poses, repeated.
template <class Render>
double medianMs(const std::vector<Eigen::Isometry3d>& poses, int repeats, Render render) {
  std::vector<double> ms;
  for (int r = 0; r < repeats; ++r) {
    for (size_t i = 0; i < poses.size(); ++i) {
      const auto t0 = Clock::now();
      const fm::DepthImage img = render(poses[i], r * 1000 + i);
      ms.push_back(fm_bench::msSince(t0));
      if (img.validCount() == 0) std::fprintf(stderr, "warning: empty frame\n");
    }
  }
  return fm_bench::median(ms);
}

void bench(const char* name, const fm::sim::World& world, const std::vector<Eigen::Isometry3d>& poses) {
  const fm::sim::RayCaster caster(world);
  const fm::sim::DepthCamera camera{fm::sim::DepthCameraSettings{}};
  const double fast = medianMs(poses, 10, [&](const Eigen::Isometry3d& p, uint64_t s) { return camera.render(caster, p, s); });
  const double slow = medianMs(poses, 1, [&](const Eigen::Isometry3d& p, uint64_t s) { return camera.renderPerRay(caster, p, s); });
  std::printf("%s_per_frame_ms_median: %.2f ms\n", name, fast);
  std::printf("%s_camera_fps: %.1f Hz\n", name, 1000.0 / fast);
  std::printf("%s_per_ray_baseline_per_frame_ms_median: %.2f ms\n", name, slow);
  std::printf("%s_speedup_over_per_ray: %.1f x\n", name, slow / fast);
}

}  // namespace

int main() {
  const std::string root = FM_SOURCE_DIR;
  const fm::sim::World office = fm::sim::loadWorldFile(root + "/config/worlds/office.yaml");
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < 12; ++i) poses.push_back(cameraAt(1.5 + 0.4 * i, 3.0 + 0.1 * i, 0.5 * i));
  std::printf("resolution: 640x480 px\n");
  bench("office", office, poses);
  const std::string map = root + "/../shared/data/maps/willow/navigation_stage_willow-full-0.05.pgm";
  if (!std::ifstream(map)) {
    std::printf("willow: skipped (no ../shared/data)\n");
    return 0;
  }
  const fm::sim::World w = fm::sim::parseWorld(
      "name: willow\nmap_image: {image: " + map + ", resolution: 0.05, origin: [0, 0], height: 2.5}\n", "willow", root);
  std::vector<Eigen::Isometry3d> wp;
  for (int i = 0; i < 12; ++i) wp.push_back(cameraAt(20.0 + i, 20.0 + 0.5 * i, 0.6 * i));
  bench("willow", w, wp);
  return 0;
}
