#include "fleet_mapping/sim/trajectory_log.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace fleet_mapping {
namespace sim {

std::vector<Pose2D> TrajectoryLog::odomInWorld() const {
  std::vector<Pose2D> out;
  if (samples_.empty()) return out;
  const Pose2D& t0 = samples_.front().truth;
  // world_T_odom = truth0 * odom0^-1
  const Pose2D& o0 = samples_.front().odom;
  const Pose2D world_T_odom = compose(t0, inverse(o0));
  for (const auto& smp : samples_) out.push_back(compose(world_T_odom, smp.odom));
  return out;
}

std::vector<Pose2D> TrajectoryLog::truth() const {
  std::vector<Pose2D> out;
  for (const auto& s : samples_) out.push_back(s.truth);
  return out;
}

double TrajectoryLog::distanceTravelled() const {
  double d = 0.0;
  for (size_t i = 1; i < samples_.size(); ++i)
    d += std::hypot(samples_[i].truth.x - samples_[i - 1].truth.x, samples_[i].truth.y - samples_[i - 1].truth.y);
  return d;
}

double TrajectoryLog::finalPositionError() const {
  if (samples_.empty()) return 0.0;
  const Pose2D o = odomInWorld().back(), t = samples_.back().truth;
  return std::hypot(o.x - t.x, o.y - t.y);
}

double TrajectoryLog::finalYawError() const {
  if (samples_.empty()) return 0.0;
  return std::abs(wrapAngle(odomInWorld().back().yaw - samples_.back().truth.yaw));
}

bool TrajectoryLog::writeCsv(const std::string& path) const {
  std::ofstream out(path + ".tmp");
  out << "t,truth_x,truth_y,truth_yaw,odom_x,odom_y,odom_yaw\n";
  for (const auto& s : samples_)
    out << s.t << ',' << s.truth.x << ',' << s.truth.y << ',' << s.truth.yaw << ',' << s.odom.x << ',' << s.odom.y
        << ',' << s.odom.yaw << '\n';
  out.close();
  return out && std::rename((path + ".tmp").c_str(), path.c_str()) == 0;
}

std::string TrajectoryLog::summary() const {
  std::ostringstream ss;
  const double dur = samples_.empty() ? 0.0 : samples_.back().t - samples_.front().t;
  ss << "samples: " << samples_.size() << " count\n"
     << "duration: " << dur << " s\n"
     << "distance_travelled: " << distanceTravelled() << " m\n"
     << "final_odom_position_error: " << finalPositionError() << " m\n"
     << "final_odom_yaw_error: " << finalYawError() * 180.0 / M_PI << " deg\n";
  return ss.str();
}

}  // namespace sim
}  // namespace fleet_mapping
