#include "fleet_mapping/mapping/pose_graph.h"

#include <ceres/ceres.h>

#include <array>
#include <cmath>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace mapping {

void PoseGraphSettings::validate() const {
  require(max_iterations > 0, "max_iterations", "must be > 0");
  require(loop_huber > 0.0, "loop_huber", "must be > 0 sigmas");
}

namespace {

// Residual of one constraint, in sigmas: b seen from a against the measured a_T_b (angle wrapped).
struct RelativePoseError {
  Pose2D m;
  double w_xy, w_yaw;
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    const T c = ceres::cos(a[2]), s = ceres::sin(a[2]);
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    r[0] = (c * dx + s * dy - T(m.x)) * T(w_xy);
    r[1] = (-s * dx + c * dy - T(m.y)) * T(w_xy);
    const T d = b[2] - a[2] - T(m.yaw);
    r[2] = ceres::atan2(ceres::sin(d), ceres::cos(d)) * T(w_yaw);
    return true;
  }
};

}  // namespace

size_t PoseGraph::addPose(const Pose2D& initial) {
  poses_.push_back(initial);
  return poses_.size() - 1;
}

void PoseGraph::addEdge(const PoseGraphEdge& e) {
  require(e.from < poses_.size() && e.to < poses_.size() && e.from != e.to, "edge", "must join two different poses of the graph");
  require(std::isfinite(e.sigma_xy) && e.sigma_xy > 0.0 && std::isfinite(e.sigma_yaw) && e.sigma_yaw > 0.0, "edge sigma",
          "must be finite and > 0");
  require(std::isfinite(e.from_T_to.x) && std::isfinite(e.from_T_to.y) && std::isfinite(e.from_T_to.yaw), "edge",
          "relative pose must be finite");
  edges_.push_back(e);
}

PoseGraphReport PoseGraph::optimise(const PoseGraphSettings& s) {
  s.validate();
  PoseGraphReport rep;
  if (poses_.size() < 2 || edges_.empty()) return rep.why = "nothing to optimise", rep;
  std::vector<std::array<double, 3>> x(poses_.size());
  for (size_t k = 0; k < poses_.size(); ++k) x[k] = {poses_[k].x, poses_[k].y, poses_[k].yaw};
  ceres::Problem problem;
  for (const PoseGraphEdge& e : edges_) {
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseError, 3, 3, 3>(
        new RelativePoseError{e.from_T_to, 1.0 / e.sigma_xy, 1.0 / e.sigma_yaw});
    problem.AddResidualBlock(cost, e.loop ? new ceres::HuberLoss(s.loop_huber) : nullptr, x[e.from].data(), x[e.to].data());
  }
  problem.SetParameterBlockConstant(x[0].data());  // the graph's frame: the first pose stays
  ceres::Solver::Options o;
  o.linear_solver_type = s.dense ? ceres::DENSE_QR : ceres::SPARSE_NORMAL_CHOLESKY;
  o.max_num_iterations = s.max_iterations;
  o.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(o, &problem, &summary);
  rep.converged = summary.termination_type == ceres::CONVERGENCE;
  rep.iterations = static_cast<int>(summary.iterations.size());
  rep.initial_cost = summary.initial_cost, rep.final_cost = summary.final_cost;
  rep.why = summary.BriefReport();
  for (size_t k = 0; k < poses_.size(); ++k) poses_[k] = {x[k][0], x[k][1], wrapAngle(x[k][2])};
  return rep;
}

}  // namespace mapping
}  // namespace fleet_mapping
