// Box triangulation from fixed cameras, on random upright boxes (0.2-1.0 m a side, any yaw, on the floor) in a
// 10 m x 8 m room watched by 4 cameras in its corners (2.8 m up, 640 x 480, 60 deg, aimed at the middle of the
// floor; two cameras: diagonally opposite corners, as two would be installed to cover a room): 250 boxes per case, each seen whole by every camera of the case, with its 9 Objectron keypoints
// projected exactly and blurred by Gaussian pixel noise. Errors against the true box, for 2, 3 and 4 cameras at
// 1 and 3 px, and for one camera (the floor fallback); the time per object (2 cameras, 1 px) is the median over the
// boxes of the fastest of 3 runs. Prints `name: value unit`; no arguments.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "../bench/bench_util.h"
#include "fleet_mapping/infrastructure/box_triangulation.h"

namespace fi = fleet_mapping::infrastructure;
using fm_bench::Clock;

namespace {

constexpr int kBoxes = 250;
constexpr double kHfovDeg = 60.0;  // the simulator's camera default (sim/world.h), 640 x 480

std::vector<fi::CameraModel> cornerCameras() {
  std::vector<fi::CameraModel> cams;
  for (const Eigen::Vector3d& at : {Eigen::Vector3d(0.3, 0.3, 2.8), Eigen::Vector3d(9.7, 0.3, 2.8),
                                    Eigen::Vector3d(9.7, 7.7, 2.8), Eigen::Vector3d(0.3, 7.7, 2.8)}) {
    fi::CameraModel c;
    c.k = fi::CameraModel::intrinsics(640, 480, kHfovDeg * M_PI / 180.0);
    c.world_T_optical = fi::CameraModel::lookAt(at, {5.0, 4.0, 0.0});
    cams.push_back(c);
  }
  return cams;
}

struct Errors {
  std::vector<double> position, size, yaw_deg;
  int near_border = 0, failed = 0, fallback = 0;
  double ms = 0.0;  // median per object
};

// A random box that every camera sees whole; near_border: a keypoint within 10 % of some image's edge.
fi::UprightBox randomBox(std::mt19937& rng, const std::vector<const fi::CameraModel*>& cams, bool& near_border) {
  std::uniform_real_distribution<double> side(0.2, 1.0), x(0.5, 9.5), y(0.5, 7.5), yaw(-M_PI, M_PI);
  for (;;) {
    fi::UprightBox b;
    b.size = {side(rng), side(rng), side(rng)};
    b.centre = {x(rng), y(rng), b.size.z() / 2};
    b.yaw = yaw(rng);
    bool whole = true;
    near_border = false;
    for (const fi::CameraModel* c : cams)
      for (const Eigen::Vector3d& p : fi::boxKeypoints(b)) {
        Eigen::Vector2d uv;
        whole = whole && c->project(p, uv) && c->inImage(uv);
        near_border = near_border || (whole && !c->inImage(uv, 0.1 * c->k.width));
      }
    if (whole) return b;
  }
}

Errors run(const std::vector<const fi::CameraModel*>& cams, double noise_px, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_px);
  Errors e;
  std::vector<double> times;
  for (int i = 0; i < kBoxes; ++i) {
    bool near = false;
    const fi::UprightBox truth = randomBox(rng, cams, near);
    e.near_border += near;
    std::vector<fi::BoxView> views;
    const fi::BoxPoints pts = fi::boxKeypoints(truth);
    for (const fi::CameraModel* c : cams) {
      fi::BoxView v;
      v.camera = c;
      for (int k = 0; k < fi::kKeypoints; ++k) {
        c->project(pts[k], v.pixels[k]);
        v.pixels[k] += Eigen::Vector2d(noise(rng), noise(rng));
      }
      views.push_back(v);
    }
    fi::BoxEstimate est;
    std::vector<double> t;  // the fastest of 3 (this VM's neighbours slow single runs down)
    for (int rep = 0; rep < 3; ++rep) {
      const auto t0 = Clock::now();
      est = fi::triangulateBox(views);
      t.push_back(fm_bench::msSince(t0));
    }
    times.push_back(fm_bench::fastest(t));
    if (!est.ok) {
      ++e.failed;
      continue;
    }
    e.fallback += est.from_floor;
    e.position.push_back((est.box.centre - truth.centre).norm());
    e.size.push_back((est.box.size - truth.size).cwiseAbs().maxCoeff());
    const double d = std::abs(std::remainder(est.box.yaw - truth.yaw, M_PI));  // an upright box is the same turned by pi
    e.yaw_deg.push_back(d * 180.0 / M_PI);
  }
  e.ms = fm_bench::median(times);
  return e;
}

double maxOf(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }

void report(const std::string& tag, const Errors& e) {
  std::printf("boxes_%s: %d count\n", tag.c_str(), kBoxes);
  std::printf("boxes_near_border_%s: %d count\n", tag.c_str(), e.near_border);
  std::printf("failed_%s: %d count\n", tag.c_str(), e.failed);
  std::printf("position_error_median_m_%s: %.4f m\n", tag.c_str(), e.position.empty() ? 0.0 : fm_bench::median(e.position));
  std::printf("position_error_max_m_%s: %.4f m\n", tag.c_str(), maxOf(e.position));
  std::printf("size_error_max_m_%s: %.4f m\n", tag.c_str(), maxOf(e.size));
  std::printf("yaw_error_max_deg_%s: %.2f deg\n", tag.c_str(), maxOf(e.yaw_deg));
}

}  // namespace

int main() {
  const std::vector<fi::CameraModel> cams = cornerCameras();
  std::printf("camera: 640 x 480 px, hfov %.0f deg, %.2f mrad per pixel\n", kHfovDeg, 1000.0 / cams[0].k.fx);
  double ms_2cams = 0.0;
  for (int n : {2, 3, 4})
    for (double px : {1.0, 3.0}) {
      std::vector<const fi::CameraModel*> used;
      for (int i : n == 2 ? std::vector<int>{0, 2} : n == 3 ? std::vector<int>{0, 1, 2} : std::vector<int>{0, 1, 2, 3})
        used.push_back(&cams[i]);
      const Errors e = run(used, px, 1000u * n + static_cast<unsigned>(px));
      report(std::to_string(n) + "cams_" + std::to_string(static_cast<int>(px)) + "px", e);
      if (n == 2 && px == 1.0) ms_2cams = e.ms;
    }
  const Errors one = run({&cams[0]}, 1.0, 17);
  report("1cam_floor_1px", one);
  std::printf("triangulation_ms_per_object: %.4f ms\n", ms_2cams);
  return 0;
}
