#pragma once
// Ground-truth and odometry poses of one drive, to say how far odometry drifted and to save the run.
#include <string>
#include <vector>

#include "fleet_mapping/common/pose2d.h"

namespace fleet_mapping {
namespace sim {

struct TrajectorySample {
  double t = 0.0;  // s
  Pose2D truth;    // world frame
  Pose2D odom;     // odom frame (starts at the origin)
};

class TrajectoryLog {
 public:
  void add(const TrajectorySample& s) { samples_.push_back(s); }
  bool empty() const { return samples_.empty(); }
  const std::vector<TrajectorySample>& samples() const { return samples_; }

  // Odometry moved into the world frame through the first ground-truth pose.
  std::vector<Pose2D> odomInWorld() const;
  std::vector<Pose2D> truth() const;
  double distanceTravelled() const;  // along the ground truth, m
  double finalPositionError() const; // |odom - truth| at the end, m
  double finalYawError() const;      // rad

  bool writeCsv(const std::string& path) const;
  // "name: value unit" lines (the project's figure format).
  std::string summary() const;

 private:
  std::vector<TrajectorySample> samples_;
};

}  // namespace sim
}  // namespace fleet_mapping
