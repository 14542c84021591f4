#include "fleet_mapping/infrastructure/box_triangulation.h"

#include <Eigen/Dense>
#include <cmath>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace infrastructure {

namespace {

using Params = Eigen::Matrix<double, 7, 1>;  // centre x, y, z, length, width, height, yaw

UprightBox boxOf(const Params& q) {
  UprightBox b;
  b.centre = q.head<3>(), b.size = q.segment<3>(3), b.yaw = q[6];
  return b;
}

Params paramsOf(const UprightBox& b) {
  Params q;
  q << b.centre, b.size, b.yaw;
  return q;
}

bool finiteView(const BoxView& v) {
  if (!v.camera) return false;
  for (const Eigen::Vector2d& p : v.pixels)
    if (!p.allFinite()) return false;
  return true;
}

// A view's camera as world -> optical rotation and translation, inverted once for the many projections a fit makes.
struct Projector {
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  const PinholeIntrinsics* k;
  const std::array<Eigen::Vector2d, kKeypoints>* pixels;
};

std::vector<Projector> projectors(const std::vector<BoxView>& views) {
  std::vector<Projector> out;
  for (const BoxView& v : views) {
    const Eigen::Isometry3d inv = v.camera->world_T_optical.inverse();
    out.push_back({inv.linear(), inv.translation(), &v.camera->k, &v.pixels});
  }
  return out;
}

// Reprojection residuals of every keypoint in every view; a point behind a camera costs a large constant.
void residuals(const Params& q, const std::vector<Projector>& views, Eigen::VectorXd& r) {
  const BoxPoints pts = boxKeypoints(boxOf(q));
  r.resize(static_cast<Eigen::Index>(views.size()) * 2 * kKeypoints);
  Eigen::Index i = 0;
  for (const Projector& v : views)
    for (int k = 0; k < kKeypoints; ++k) {
      const Eigen::Vector3d c = v.R * pts[k] + v.t;
      const Eigen::Vector2d e = c.z() > 1e-6 ? CameraModel::pixelOf(*v.k, c) - (*v.pixels)[k] : Eigen::Vector2d(1e3, 1e3);
      r[i++] = e.x();
      r[i++] = e.y();
    }
}

// The box's bottom on the floor: its centre half its height above.
struct Floor {
  bool pinned = false;
  double z = 0.0;
  void apply(Params& q) const {
    if (pinned) q[2] = z + 0.5 * q[5];
  }
};

// Levenberg-Marquardt with forward-difference Jacobians (the centre's height follows the box's when pinned).
Params refine(Params q, const std::vector<BoxView>& views, int iterations, const Floor& floor = {}) {
  floor.apply(q);
  const std::vector<Projector> proj = projectors(views);
  Eigen::VectorXd r, rn, rd;
  residuals(q, proj, r);
  double cost = r.squaredNorm(), lambda = 1e-3;
  Eigen::MatrixXd J(r.size(), 7);
  for (int it = 0; it < iterations; ++it) {
    for (int j = 0; j < 7; ++j) {
      if (floor.pinned && j == 2) {
        J.col(j).setZero();
        continue;
      }
      Params d = q;
      const double h = j == 6 ? 1e-6 : 1e-6 * std::max(1.0, std::abs(q[j]));
      d[j] += h;
      floor.apply(d);
      residuals(d, proj, rd);
      J.col(j) = (rd - r) / h;
    }
    const Eigen::Matrix<double, 7, 7> JtJ = J.transpose() * J;
    const Params g = J.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 8 && !improved; ++tries) {
      Eigen::Matrix<double, 7, 7> A = JtJ;
      A.diagonal() *= 1.0 + lambda;
      if (floor.pinned) A(2, 2) = 1.0;  // no step of its own
      const Params step = A.ldlt().solve(-g);
      Params next = q + step;
      next.segment<3>(3) = next.segment<3>(3).cwiseMax(1e-3);  // sizes stay positive
      floor.apply(next);
      residuals(next, proj, rn);
      if (rn.squaredNorm() < cost) {
        const double gain = cost - rn.squaredNorm();
        q = next, r.swap(rn), cost = r.squaredNorm(), lambda = std::max(1e-9, lambda * 0.3), improved = true;
        if (step.norm() < 1e-7 || gain < 1e-10 * cost) return q;  // converged
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;
  }
  return q;
}

double cameraRms(const UprightBox& box, const BoxView& v) { return reprojectionRms(box, {v}); }

// One camera: the bottom corners (Objectron's y below: 1, 2, 5, 6) where their rays meet the floor, the top ones
// on the verticals above them; then the same refinement, which one view constrains weakly.
bool fromFloor(const BoxView& v, UprightBox& box) {
  BoxPoints p;
  Eigen::Vector3d bottom_mean = Eigen::Vector3d::Zero();
  for (int k : {1, 2, 5, 6}) {
    const Ray r = v.camera->ray(v.pixels[k]);
    if (r.direction.z() > -1e-6) return false;  // the ray never reaches the floor
    p[k] = r.origin + r.direction * (-r.origin.z() / r.direction.z());
    bottom_mean += p[k] / 4.0;
  }
  // Each top corner: the point of its ray nearest the vertical line above its bottom corner.
  const int below[9] = {0, 0, 0, 1, 2, 0, 0, 5, 6};
  for (int k : {3, 4, 7, 8}) {
    const Ray r = v.camera->ray(v.pixels[k]);
    const Eigen::Vector3d base = p[below[k]];
    Eigen::Vector3d top;
    if (!nearestPoint({r, Ray{base, Eigen::Vector3d::UnitZ()}}, top)) return false;
    p[k] = Eigen::Vector3d(base.x(), base.y(), std::max(0.0, top.z()));
  }
  p[0] = bottom_mean;
  p[0].z() = 0.0;
  for (int k : {3, 4, 7, 8}) p[0].z() += p[k].z() / 8.0;
  box = boxFromKeypoints(p);
  return true;
}

}  // namespace

void TriangulationSettings::validate() const {
  require(max_iterations >= 0 && max_iterations <= 1000, "max_iterations", "must be in 0..1000");
  require(outlier_px > 0.0, "outlier_px", "must be > 0 px");
  require(floor_snap >= 0.0 && floor_snap < 10.0, "floor_snap", "must be in [0, 10) m");
  require(std::isfinite(floor_z), "floor_z", "must be finite");
}

bool nearestPoint(const std::vector<Ray>& rays, Eigen::Vector3d& p) {
  // Sum over rays of (I - d d^T) (p - o) = 0.
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const Ray& r : rays) {
    const Eigen::Matrix3d m = Eigen::Matrix3d::Identity() - r.direction * r.direction.transpose();
    A += m, b += m * r.origin;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(A);
  if (rays.size() < 2 || eig.eigenvalues()[0] < 1e-9 * std::max(1.0, eig.eigenvalues()[2])) return false;
  p = A.ldlt().solve(b);
  return p.allFinite();
}

double reprojectionRms(const UprightBox& box, const std::vector<BoxView>& views) {
  if (views.empty()) return 0.0;
  Eigen::VectorXd r;
  residuals(paramsOf(box), projectors(views), r);
  return std::sqrt(r.squaredNorm() / (static_cast<double>(r.size()) / 2.0));
}

BoxEstimate triangulateBox(const std::vector<BoxView>& all, const TriangulationSettings& s) {
  BoxEstimate e;
  std::vector<BoxView> views;
  for (const BoxView& v : all)
    if (finiteView(v)) views.push_back(v);
  if (views.empty()) return e.why = "no camera with 9 finite keypoints", e;
  if (views.size() == 1) {
    if (!s.floor_fallback) return e.why = "one camera only", e;
    if (!fromFloor(views[0], e.box)) return e.why = "one camera, and its bottom corners' rays miss the floor", e;
    e.box = boxOf(refine(paramsOf(e.box), views, s.max_iterations, Floor{true, s.floor_z}));
    e.ok = true, e.from_floor = e.on_floor = true, e.cameras = 1, e.rms_px = reprojectionRms(e.box, views);
    return e;
  }
  for (;;) {
    BoxPoints p;
    for (int k = 0; k < kKeypoints; ++k) {
      std::vector<Ray> rays;
      for (const BoxView& v : views) rays.push_back(v.camera->ray(v.pixels[k]));
      if (!nearestPoint(rays, p[k])) return e.why = "the cameras' rays to keypoint " + std::to_string(k) + " are parallel", e;
    }
    e.box = boxOf(refine(paramsOf(boxFromKeypoints(p)), views, s.max_iterations));
    // The camera that fits worst goes when it is an outlier and two others remain.
    size_t worst = 0;
    double worst_rms = -1.0;
    for (size_t i = 0; i < views.size(); ++i) {
      const double rms = cameraRms(e.box, views[i]);
      if (rms > worst_rms) worst_rms = rms, worst = i;
    }
    if (worst_rms <= s.outlier_px || views.size() <= 2) break;
    views.erase(views.begin() + static_cast<std::ptrdiff_t>(worst));
  }
  // A box whose bottom came out near the floor stands on it, when standing there fits the pixels as well (within
  // 10 % and a tenth of a pixel): refitted so. A box on a low step keeps its height.
  if (s.floor_snap > 0.0 && std::abs(e.box.centre.z() - 0.5 * e.box.size.z() - s.floor_z) < s.floor_snap) {
    const UprightBox standing = boxOf(refine(paramsOf(e.box), views, s.max_iterations, Floor{true, s.floor_z}));
    if (reprojectionRms(standing, views) <= 1.1 * reprojectionRms(e.box, views) + 0.1) e.box = standing, e.on_floor = true;
  }
  e.ok = true, e.cameras = static_cast<int>(views.size()), e.rms_px = reprojectionRms(e.box, views);
  if (!e.box.centre.allFinite() || !e.box.size.allFinite()) return BoxEstimate{false, "the fit diverged", {}, 0.0, 0, false, false};
  return e;
}

}  // namespace infrastructure
}  // namespace fleet_mapping
