#include "fleet_mapping/sim/simulation.h"

#include <cmath>

#include "fleet_mapping/common/pose_lift.h"
#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/robot/track_command.h"
#include "fleet_mapping/sim/collision.h"

namespace fleet_mapping {
namespace sim {

void SimSettings::validate() const {
  require(physics_rate_hz >= 10.0 && physics_rate_hz <= 2000.0, "physics_rate_hz", "must be in [10, 2000] Hz");
  require(command_timeout > 0.0, "command_timeout", "must be > 0 s");
  camera.validate();
  base.validate();
  drift.validate();
}

Simulation::Simulation(World world, const SimSettings& settings)
    : world_(std::move(world)), s_(settings), caster_(world_), camera_(settings.camera) {
  s_.validate();
}

size_t Simulation::addRobot(const std::string& name, const robot::RobotModel& model, const Pose2D& start) {
  TrackedBaseSettings b = s_.base;
  b.track_width = model.track_width;
  const uint64_t seed = s_.seed * 1000003ULL + robots_.size();
  const double calibrated_width = model.track_width * s_.base.turn_slip;  // as a calibrated robot's odometry
  robots_.push_back({name, model, TrackedBase(b, start), WheelOdometry(calibrated_width, s_.drift, seed)});
  return robots_.size() - 1;
}

void Simulation::commandTracks(size_t i, double left, double right) {
  robots_[i].cmd_left = left;
  robots_[i].cmd_right = right;
  robots_[i].last_command_time = time_;
}

void Simulation::commandTwist(size_t i, double v, double w) {
  const robot::TrackSpeeds t = robot::trackSpeeds(v, w, robots_[i].model.track_width);
  commandTracks(i, t.left, t.right);
}

void Simulation::step() {
  const double dt = this->dt();
  for (size_t i = 0; i < robots_.size(); ++i) {
    SimRobot& r = robots_[i];
    const bool fresh = time_ - r.last_command_time <= s_.command_timeout;
    const Pose2D before = r.base.pose();
    r.base.step(dt, fresh ? r.cmd_left : 0.0, fresh ? r.cmd_right : 0.0);
    if (footprintCollides(world_, bodiesExcept(i), r.model.footprint, r.base.pose(), r.model.height)) {
      r.robot_contacts += !footprintCollides(world_, {}, r.model.footprint, r.base.pose(), r.model.height);
      r.base.setPose(before);  // a bumper: the robot stays where it was, tracks stalled
      r.base.stop();
      ++r.collisions;
    }
    const double ground = (1.0 - s_.base.longitudinal_slip) * dt;  // calibrated: encoder speed x ground factor
    r.odometry.update(r.base.leftSpeed() * ground, r.base.rightSpeed() * ground);
  }
  time_ += dt;
}

long Simulation::findRobot(const std::string& name) const {
  for (size_t i = 0; i < robots_.size(); ++i)
    if (robots_[i].name == name) return static_cast<long>(i);
  return -1;
}

Eigen::Isometry3d Simulation::cameraPose(size_t i) const {
  return liftPose(robots_[i].base.pose()) * robots_[i].model.base_T_camera;
}

DepthImage Simulation::renderCamera(size_t i) {
  SimRobot& r = robots_[i];
  const uint64_t seed = (s_.seed * 7919ULL + i) * 1000003ULL + r.frames++;
  return camera_.render(caster_, cameraPose(i), seed, bodiesExcept(i));
}

Prism Simulation::body(const SimRobot& r) const {
  Eigen::Vector2d lo = r.model.footprint.front(), hi = lo;
  for (const auto& p : r.model.footprint) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Pose2D& pose = r.base.pose();
  const Pose2D centre = compose(pose, {0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), 0.0});
  return Prism::box({centre.x, centre.y}, hi - lo, pose.yaw, 0.0, r.model.height, "robot/" + r.name);
}

bool Simulation::moveObject(const std::string& name, double x, double y, double yaw) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(yaw)) return false;
  bool moved = false;
  for (Prism& p : world_.prisms)
    if (p.label == "object/" + name) p.center = Eigen::Vector2d(x, y), p.yaw = yaw, moved = true;
  for (WorldObject& o : world_.objects)
    if (o.name == name) o.position.head<2>() = Eigen::Vector2d(x, y);
  return moved;
}

std::vector<Prism> Simulation::bodiesExcept(size_t i) const {
  std::vector<Prism> out;
  if (!s_.robots_visible) return out;
  for (size_t j = 0; j < robots_.size(); ++j)
    if (j != i) out.push_back(body(robots_[j]));
  return out;
}

}  // namespace sim
}  // namespace fleet_mapping
