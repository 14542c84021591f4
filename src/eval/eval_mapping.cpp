// Map accuracy in the simulator against the ground-truth world, with and without drift correction.
// Drives robot1 along config/demo_route.yaml (the demo drive) through config/worlds/office.yaml with the drift of
// config/sim.yaml, maps at 1 cm, and prints precision / recall (within 2 cells) / coverage per case.
// Usage: eval_mapping [results_dir]   (writes eval_<case>.png maps there when given)
#include <cstdio>
#include <opencv2/imgcodecs.hpp>

#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/common/text_file.h"
#include "fleet_mapping/eval/mapping_run.h"
#include "fleet_mapping/sim/sim_params.h"
#include "fleet_mapping/sim/world_loader.h"

namespace fm = fleet_mapping;

namespace {

void savePicture(const fm::OccupancyGridData& g, const std::string& path) {
  cv::Mat img(g.height, g.width, CV_8U);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const int8_t v = g.at(x, y);
      img.at<uint8_t>(g.height - 1 - y, x) = v < 0 ? 205 : static_cast<uint8_t>(255 - v * 255 / 100);
    }
  cv::imwrite(path, img);
}

void report(const char* name, const fm::eval::MappingRunResult& r) {
  std::printf("%s_precision: %.4f ratio\n", name, r.accuracy.precision);
  std::printf("%s_recall: %.4f ratio\n", name, r.accuracy.recall);
  std::printf("%s_coverage: %.4f ratio\n", name, r.accuracy.coverage);
  std::printf("%s_occupied_iou: %.4f ratio\n", name, r.accuracy.iou);
  std::printf("%s_final_pose_error: %.4f m\n", name, r.final_position_error);
  std::printf("%s_final_yaw_error: %.3f deg\n", name, r.final_yaw_error * 180.0 / M_PI);
  std::printf("%s_odometry_error: %.4f m\n", name, r.odom_position_error);
  std::printf("%s_frames: %zu count\n", name, r.frames);
  std::printf("%s_matches_applied: %zu count\n", name, r.matches);
  std::printf("%s_per_frame_ms_median: %.2f ms\n", name, r.insert_ms_median);
  for (const auto& kv : r.match_refusals) std::printf("# %s: %zu matches refused: %s\n", name, kv.second, kv.first.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  const std::string root = FM_SOURCE_DIR, out = argc > 1 ? argv[1] : "";
  try {
    const fm::sim::World world = fm::sim::loadWorldFile(root + "/config/worlds/office.yaml");
    fm::eval::MappingRunOptions o;
    o.urdf_xml = fm::readTextFile(root + "/urdf/tracked_robot.urdf");
    o.sim = fm::sim::readSimSettings(fm::YamlParamSource::fromFile(root + "/config/sim.yaml"));
    o.route = fm::sim::readRoute(fm::YamlParamSource::fromFile(root + "/config/demo_route.yaml"));
    std::printf("route_duration: %.1f s\n", o.route.duration());
    struct Case {
      const char* name;
      bool drift, correction;
    };
    for (const Case c : {Case{"drift_corrected", true, true}, Case{"drift_uncorrected", true, false},
                         Case{"no_drift_reference", false, false}}) {
      fm::eval::MappingRunOptions run = o;
      if (!c.drift) run.sim.drift = fm::sim::OdometryDriftSettings{};
      run.matcher.enabled = c.correction;
      const fm::eval::MappingRunResult r = fm::eval::runMappingInSim(world, run);
      report(c.name, r);
      if (!out.empty()) savePicture(r.mapper.occupancy(), out + "/eval_" + c.name + ".png");
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "eval_mapping: %s\n", e.what());
    return 1;
  }
  return 0;
}
