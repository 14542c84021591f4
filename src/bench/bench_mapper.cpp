// Mapper figures on real and simulated data, one per line:
//  - per-frame insertion (band scan + ray clearing, 1 cm) of ../shared/data/pcd/pcl_test/office1.pcd
//    (640x480), median of many runs, without and with scan matching;
//  - depth odometry on the same cloud (band scan matched against its local map), per frame;
//  - OctoMap's insertion of the same cloud at 5 cm in the same run, when liboctomap-dev is installed;
//  - grid memory after the demo drive through the office world, and for a 50 m x 50 m explored area;
//  - loop closure: a 200-pose graph optimised (sparse Cholesky; dense QR as the baseline).
#include <algorithm>
#include <chrono>

#include "bench_util.h"
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/common/text_file.h"
#include "fleet_mapping/eval/mapping_run.h"
#include "fleet_mapping/io/pcd_file.h"
#include "fleet_mapping/mapping/depth_odometry.h"
#include "fleet_mapping/mapping/pose_graph.h"
#include "fleet_mapping/sim/sim_params.h"
#include "fleet_mapping/sim/world_loader.h"
#ifdef FM_HAVE_OCTOMAP
#include <octomap/octomap.h>
#endif

namespace fm = fleet_mapping;
using fm_bench::Clock;

namespace {

using fm_bench::median;
using fm_bench::msSince;

// A level optical frame at height h above the floor (map: z up; optical: z forward, y down).
Eigen::Isometry3d levelSensor(double h) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0, 0, h);
  t.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return t;
}

// The floor is where the lowest few percent of points are: optical y grows downwards.
double estimateSensorHeight(const std::vector<Eigen::Vector3f>& pts) {
  std::vector<float> ys;
  for (const auto& p : pts)
    if (p.allFinite()) ys.push_back(p.y());
  std::nth_element(ys.begin(), ys.begin() + ys.size() * 98 / 100, ys.end());
  return ys[ys.size() * 98 / 100];
}

// Depth odometry on the same 640x480 cloud, the robot standing still: band scan, match against the local map
// (windows 0.10 m / 4 deg), insertion out to 6 m; the sensor is the base frame here.
void benchDepthOdometry(const std::vector<Eigen::Vector3f>& points, const Eigen::Isometry3d& base_T_sensor) {
  fm::mapping::DepthOdometrySettings s;
  s.map.robot_height = 0.34;
  fm::mapping::DepthOdometry odometry(s, base_T_sensor);
  std::vector<double> ms_per_frame;
  for (int i = 0; i < 60; ++i) {
    const auto t0 = Clock::now();
    odometry.update(fm::PointView::of(points), i / 15.0, fm::Pose2D{});
    if (i > 0) ms_per_frame.push_back(msSince(t0));
  }
  std::printf("depth_odometry_ms_per_frame: %.2f ms\n", median(ms_per_frame));
  std::printf("depth_odometry_drift_standing_still: %.4f m\n", std::hypot(odometry.pose().x, odometry.pose().y));
}

void benchOffice(const std::string& path) {
  fm::io::XyzCloud cloud;
  std::string why;
  if (!fm::io::loadPcdXyz(path, cloud, why)) {
    std::printf("office1: skipped (%s)\n", why.c_str());
    return;
  }
  const double h = estimateSensorHeight(cloud.points);
  const Eigen::Isometry3d T = levelSensor(h);
  std::printf("office1_points: %zu count\n", cloud.points.size());
  std::printf("office1_sensor_height_estimated: %.2f m\n", h);
  fm::mapping::MapperSettings ms;
  ms.robot_height = 0.34;  // the URDF's
  // Without matching, with it, and with every candidate scored (the branch and bound's baseline).
  for (int matching : {0, 1, 2}) {
    fm::mapping::MatcherSettings mt;
    mt.enabled = matching > 0;
    if (matching == 2) mt.search_block = 1;
    fm::mapping::Mapper mapper(ms, mt);
    std::vector<double> ms_per_frame;
    for (int i = 0; i < 60; ++i) {
      const auto t0 = Clock::now();
      mapper.insert(fm::PointView::of(cloud.points), T);
      if (i > 0) ms_per_frame.push_back(msSince(t0));  // the first one only creates tiles
    }
    const char* names[] = {"office1_per_frame_ms_median", "office1_per_frame_ms_median_with_matching",
                           "office1_per_frame_ms_median_with_exhaustive_matching"};
    std::printf("%s: %.2f ms\n", names[matching], median(ms_per_frame));
  }
  benchDepthOdometry(cloud.points, T);
  std::vector<double> band;
  for (int i = 0; i < 30; ++i) {
    const auto t0 = Clock::now();
    const auto scan = fm::mapping::buildBandScan(fm::PointView::of(cloud.points), T, ms);
    band.push_back(msSince(t0));
  }
  std::printf("office1_band_scan_ms_median: %.2f ms\n", median(band));
#ifdef FM_HAVE_OCTOMAP
  octomap::Pointcloud oc;
  for (const auto& p : cloud.points) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3d w = T * p.cast<double>();
    oc.push_back(static_cast<float>(w.x()), static_cast<float>(w.y()), static_cast<float>(w.z()));
  }
  std::vector<double> octo;
  for (int i = 0; i < 3; ++i) {
    octomap::OcTree tree(0.05);
    const auto t0 = Clock::now();
    tree.insertPointCloud(oc, octomap::point3d(0, 0, static_cast<float>(h)), ms.max_range);
    octo.push_back(msSince(t0));
  }
  std::printf("octomap_5cm_per_frame_ms_median: %.1f ms\n", median(octo));
  std::vector<double> ours;  // same run, same cloud, for the ratio
  fm::mapping::MatcherSettings off;
  off.enabled = false;
  fm::mapping::Mapper mapper(ms, off);
  for (int i = 0; i < 20; ++i) {
    const auto t0 = Clock::now();
    mapper.insert(fm::PointView::of(cloud.points), T);
    if (i > 0) ours.push_back(msSince(t0));
  }
  std::printf("octomap_5cm_over_band_mapper_1cm: %.1f x\n", median(octo) / median(ours));
#else
  std::printf("octomap: skipped (liboctomap-dev not installed)\n");
#endif
}

void benchMemory(const std::string& root) {
  const fm::sim::World world = fm::sim::loadWorldFile(root + "/config/worlds/office.yaml");
  fm::eval::MappingRunOptions o;
  o.urdf_xml = fm::readTextFile(root + "/urdf/tracked_robot.urdf");
  o.sim = fm::sim::readSimSettings(fm::YamlParamSource::fromFile(root + "/config/sim.yaml"));
  o.route = fm::sim::readRoute(fm::YamlParamSource::fromFile(root + "/config/demo_route.yaml"));
  o.frame_stride = 3;
  const auto run = fm::eval::runMappingInSim(world, o);
  const auto& g = run.mapper.grid();
  int x0, y0, x1, y1;
  g.bounds(x0, y0, x1, y1);
  std::printf("office_drive_grid_memory: %.2f MB\n", g.memoryBytes() / 1e6);
  std::printf("office_drive_tiles: %zu count\n", g.tileCount());
  std::printf("office_drive_dense_int8_canvas_same_bounds: %.2f MB\n", (double)(x1 - x0) * (y1 - y0) / 1e6);
  fm::mapping::TiledGrid big(0.01);
  for (int y = 0; y < 5000; ++y)
    for (int x = 0; x < 5000; ++x) big.update(x, y, -13, -64, 112);
  std::printf("explored_50m_x_50m_grid_memory: %.1f MB\n", big.memoryBytes() / 1e6);
  std::printf("explored_50m_x_50m_dense_float_canvas: %.1f MB\n", 5000.0 * 5000.0 * 4 / 1e6);
}

// A 200-pose drive of ten 20-pose laps of a square with noisy odometry and a loop constraint back to the first
// lap at every corner (36 loops): the optimisation's time, sparse against a dense solver as the baseline.
void benchPoseGraph() {
  std::mt19937 rng(5);
  std::normal_distribution<double> n_xy(0.0, 0.02), n_yaw(0.0, 0.01);
  fm::mapping::PoseGraph graph;
  fm::Pose2D truth, odom, last;
  std::vector<fm::Pose2D> truths;
  for (int k = 0; k < 200; ++k) {
    graph.addPose(odom), truths.push_back(truth);
    const fm::Pose2D step{1.0, 0.0, k % 5 == 4 ? M_PI / 2 : 0.0}, measured{1.0 + n_xy(rng), n_xy(rng), step.yaw + n_yaw(rng) + 0.01};
    if (k > 0) graph.addEdge({static_cast<size_t>(k - 1), static_cast<size_t>(k), last, 0.02, 0.01, false});
    last = measured;
    truth = fm::compose(truth, step), odom = fm::compose(odom, measured);
    if (k >= 20 && k % 5 == 4) graph.addEdge({static_cast<size_t>(k % 20), static_cast<size_t>(k), fm::compose(fm::inverse(truths[k % 20]), truths[k]), 0.02, 0.01, true});
  }
  for (bool dense : {false, true}) {
    fm::mapping::PoseGraph g = graph;
    fm::mapping::PoseGraphSettings s;
    s.dense = dense;
    const auto t0 = Clock::now();
    const auto rep = g.optimise(s);
    const double ms = msSince(t0);
    double worst = 0.0;
    for (size_t k = 0; k < truths.size(); ++k) worst = std::max(worst, std::hypot(g.poses()[k].x - truths[k].x, g.poses()[k].y - truths[k].y));
    std::printf(dense ? "loop_closure_200_nodes_dense_ms: %.2f ms\n" : "loop_closure_200_nodes_ms: %.2f ms\n", ms);
    if (!dense) std::printf("loop_closure_200_nodes_worst_error: %.3f m\nloop_closure_200_nodes_iterations: %d count\n", worst, rep.iterations);
  }
}

}  // namespace

int main() {
  const std::string root = FM_SOURCE_DIR;
  benchPoseGraph();
  std::printf("resolution: 0.01 m\n");
  benchOffice(root + "/../shared/data/pcd/pcl_test/office1.pcd");
  benchMemory(root);
  return 0;
}
