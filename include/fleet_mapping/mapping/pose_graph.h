#pragma once
// A 2D pose graph for loop closure: poses (x, y, yaw) joined by relative-pose constraints (odometry between
// consecutive submaps, loop closures found by matching), the first pose held fixed, optimised by Ceres
// (sparse normal Cholesky). Loop constraints get a Huber loss; it does not make a grossly wrong loop harmless
// (3 m off at 2 cm sigma bends a 40-pose square by 2.8 m): the loop finder must refuse those.
#include <string>
#include <vector>

#include "fleet_mapping/common/pose2d.h"

namespace fleet_mapping {
namespace mapping {

struct PoseGraphEdge {
  size_t from = 0, to = 0;
  Pose2D from_T_to;         // where `to` lies in `from`'s frame
  double sigma_xy = 0.05;   // m, one sigma of the constraint's translation
  double sigma_yaw = 0.02;  // rad
  bool loop = false;        // a loop closure: robust loss
};

struct PoseGraphSettings {
  int max_iterations = 50;
  double loop_huber = 2.0;  // sigmas: loop residuals beyond it count linearly
  bool dense = false;       // dense QR instead of sparse Cholesky (a baseline for the benchmark)
  void validate() const;    // throws SettingsError naming the field
};

struct PoseGraphReport {
  bool converged = false;
  int iterations = 0;
  double initial_cost = 0.0, final_cost = 0.0;
  std::string why;  // Ceres's summary line
};

class PoseGraph {
 public:
  size_t addPose(const Pose2D& initial);
  void addEdge(const PoseGraphEdge& e);  // throws SettingsError: unknown pose, non-positive or non-finite sigma
  PoseGraphReport optimise(const PoseGraphSettings& s = {});
  const std::vector<Pose2D>& poses() const { return poses_; }
  const std::vector<PoseGraphEdge>& edges() const { return edges_; }

 private:
  std::vector<Pose2D> poses_;
  std::vector<PoseGraphEdge> edges_;
};

}  // namespace mapping
}  // namespace fleet_mapping
