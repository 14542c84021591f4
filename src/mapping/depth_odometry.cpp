#include "fleet_mapping/mapping/depth_odometry.h"

#include <algorithm>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "fleet_mapping/common/pose_lift.h"
#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace mapping {

void TrackMotionSettings::validate() const {
  require(track_width > 0.0 && std::isfinite(track_width), "motion/track_width", "must be > 0");
  require(turn_slip >= 1.0 && std::isfinite(turn_slip), "motion/turn_slip", "must be >= 1 (1 = no slip)");
  require(longitudinal_slip >= 0.0 && longitudinal_slip < 1.0, "motion/longitudinal_slip", "must be in [0, 1)");
  require(max_track_accel >= 0.0 && std::isfinite(max_track_accel), "motion/max_track_accel", "must be >= 0");
}

Pose2D trackMotion(double left, double right, double dt, const TrackMotionSettings& s) {
  const double v = 0.5 * (left + right) * (1.0 - s.longitudinal_slip);
  const double w = (right - left) * (1.0 - s.longitudinal_slip) / (s.track_width * s.turn_slip);  // tracks slip turning too
  const double a = w * dt;
  if (std::abs(a) < 1e-9) return {v * dt, 0.0, 0.0};
  return {v / w * std::sin(a), v / w * (1.0 - std::cos(a)), wrapAngle(a)};  // along the arc
}

// One step of dt with each track moved towards its command by at most max_track_accel * dt.
void CommandedMotion::ramp(double dt) {
  const auto towards = [&](double v, double goal) {
    const double most = s_.max_track_accel > 0 ? s_.max_track_accel * dt : 1e300;
    return v + std::max(-most, std::min(most, goal - v));
  };
  const double l0 = track_left_, r0 = track_right_;
  track_left_ = towards(track_left_, left_), track_right_ = towards(track_right_, right_);
  motion_ = compose(motion_, trackMotion(0.5 * (l0 + track_left_), 0.5 * (r0 + track_right_), dt, s_));
}

void CommandedMotion::integrateTo(double t) {
  constexpr double kStep = 0.005;  // s, the ramp's integration step
  while (t - integrated_to_ > 1e-12) {
    const double dt = std::min(kStep, t - integrated_to_);
    ramp(dt);
    integrated_to_ += dt;
  }
}

void CommandedMotion::advance(double t) {
  if (!commanded_) return;  // nothing moves before the first command
  const double stale_at = commanded_at_ + timeout_;
  if (integrated_to_ < stale_at) integrateTo(std::min(t, stale_at));
  if (t > stale_at) left_ = right_ = 0.0, integrateTo(t);  // stale: the firmware stops the tracks
}

void CommandedMotion::command(double t, double left, double right) {
  if (!std::isfinite(t) || !std::isfinite(left) || !std::isfinite(right)) return;
  advance(t);
  if (!commanded_) integrated_to_ = t;
  left_ = left, right_ = right, commanded_at_ = t, commanded_ = true;
}

Pose2D CommandedMotion::takeUntil(double t) {
  advance(t);
  const Pose2D m = motion_;
  motion_ = {};
  return m;
}

void DepthOdometrySettings::validate() const {
  map.validate();
  matcher.validate();
  motion.validate();
  require(matcher.enabled, "matcher/enabled", "depth odometry needs matching");
  require(local_map_radius > 0.0, "local_map_radius", "must be > 0");
  require(reseed_scans >= 0, "reseed_scans", "must be >= 0");
  require(lost_after >= 1, "lost_after", "must be >= 1");
  require(recovery_linear_window >= 0.0 && recovery_angular_window >= 0.0, "recovery_linear_window", "windows must be >= 0");
  require(recovery_min_score > 0.0 && recovery_min_score <= 1.0, "recovery_min_score", "must be in (0, 1]");
  require(recovery_frames >= 0, "recovery_frames", "must be >= 0");
  require(max_frame_gap > 0.0, "max_frame_gap", "must be > 0");
  require(matched_sigma_xy > 0.0 && matched_sigma_yaw > 0.0, "matched_sigma_xy", "sigmas must be > 0");
  require(coast_sigma_fraction >= 0.0, "coast_sigma_fraction", "must be >= 0");
  require(degenerate_below >= 0.0 && degenerate_below <= 0.5, "degenerate_below", "must be in [0, 0.5]");
  require(std::isfinite(blind_turn_time) && blind_turn_time >= 0.0, "blind_turn_time", "must be >= 0 s");
}

Eigen::Matrix2d scanConstraint(const BandScan& scan, double max_range, int span) {
  const int n = static_cast<int>(scan.hit.size());
  const auto usable = [&](int i) { return i >= 0 && i < n && scan.hit[i] <= max_range; };
  Eigen::Matrix2d info = Eigen::Matrix2d::Zero();
  int used = 0;
  for (int i = 0; i < n; ++i) {
    if (!usable(i) || !usable(i - span) || !usable(i + span)) continue;
    const Eigen::Vector2f d = scan.hit_xy[i + span] - scan.hit_xy[i - span];
    const float gap = 0.05f + 2.0f * span * static_cast<float>(scan.step) * scan.hit[i] * 3.0f;  // a jump: an edge
    if (d.norm() < 1e-6f || d.norm() > gap) continue;
    const Eigen::Vector2d normal(-d.y() / d.norm(), d.x() / d.norm());
    info += normal * normal.transpose();
    ++used;
  }
  return used > 0 ? Eigen::Matrix2d(info / used) : Eigen::Matrix2d::Zero();
}

bool pinsOneWayOnly(const Eigen::Matrix2d& constraint, double below) {
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(constraint, Eigen::EigenvaluesOnly).eigenvalues().minCoeff() < below;
}

const char* toString(OdometryState s) {
  switch (s) {
    case OdometryState::kTracking: return "tracking";
    case OdometryState::kDegenerate: return "degenerate";
    case OdometryState::kCoasting: return "coasting";
    case OdometryState::kLost: return "lost";
  }
  return "?";
}

DepthOdometry::DepthOdometry(const DepthOdometrySettings& s, const Eigen::Isometry3d& base_T_camera)
    : s_(s), base_T_camera_(base_T_camera) {
  s_.validate();
  startLocalMap(false);
}

// A fresh local map whose frame is odom, placed so the commanded pose maps onto the current estimate.
void DepthOdometry::startLocalMap(bool reseed) {
  local_ = std::make_unique<Mapper>(s_.map, s_.matcher);
  local_->setMapToOdom(compose(pose_, inverse(commanded_)));
  if (reseed)
    for (const BandScan& b : recent_) local_->insertScan(b);
  if (!reseed) recent_.clear();
  local_start_ = pose_;
  ++maps_started_;
}

OdometryState DepthOdometry::stateAfter(const InsertReport& r, bool had_map) {
  if (r.match.ok) {
    misses_ = 0;
    return r.match.pinned_x && r.match.pinned_y ? OdometryState::kTracking : OdometryState::kDegenerate;
  }
  if (!had_map && r.inserted) return OdometryState::kTracking;  // the local map's first frame is its reference
  return ++misses_ >= s_.lost_after ? OdometryState::kLost : OdometryState::kCoasting;
}

// Why a frame must be refused before it touches anything, or empty.
std::string DepthOdometry::refusal(double stamp, const Pose2D& step) const {
  if (!std::isfinite(stamp) || !std::isfinite(step.x) || !std::isfinite(step.y) || !std::isfinite(step.yaw))
    return "stamp or commanded motion is not finite";
  if (started_ && stamp < last_stamp_) return "stamp went backwards";
  return "";
}

// Tracking that the scan's shape pins one direction only is degenerate.
OdometryState DepthOdometry::shapeChecked(OdometryState state, const InsertReport& r, const Eigen::Matrix2d& constraint) const {
  const bool one_way = pinsOneWayOnly(constraint, s_.degenerate_below);
  return state == OdometryState::kTracking && r.match.ok && one_way ? OdometryState::kDegenerate : state;
}

// The local map's matcher searching wide, coarser in angle, and stricter.
MatcherSettings DepthOdometry::recoveryMatcher() const {
  MatcherSettings m = s_.matcher;
  m.linear_window = s_.recovery_linear_window, m.angular_window = s_.recovery_angular_window;
  m.angular_step = std::max(m.angular_step, 0.5 * M_PI / 180.0);
  m.score_over_all_points = false;  // over every point, a partly new view scored too low to be found again
  m.min_score = std::max(m.min_score, s_.recovery_min_score);
  return m;
}

// Lost: the local map is kept and searched wide, until the commands carried it beyond that search or too many frames
// went by: then a new local map where it is. Found again: back to normal. Far from the local map's start: a new one
// from the newest scans.
void DepthOdometry::manageLocalMap(OdometryState state) {
  if (state == OdometryState::kLost) {
    ++frames_lost_;
    if (misses_ == s_.lost_after) local_->setRecovery(recoveryMatcher());
    const bool beyond = coasted_ > s_.recovery_linear_window || misses_ >= s_.lost_after + s_.recovery_frames;
    if (local_->recovering() && beyond) startLocalMap(false);  // the new map searches normally
    return;
  }
  coasted_ = 0.0;
  if (local_->recovering()) local_->setRecovery(std::nullopt);  // matched again
  if (std::hypot(pose_.x - local_start_.x, pose_.y - local_start_.y) > s_.local_map_radius) startLocalMap(true);
}

namespace {
// A frame of points none of which is valid: the camera is against something nearer than it measures.
bool blind(const PointView& cloud) {
  if (cloud.count == 0) return false;  // nothing sent: no evidence either way
  for (size_t i = 0; i < cloud.count; ++i)
    if (cloud.at(i).allFinite()) return false;
  return true;
}
}  // namespace

OdometryEstimate DepthOdometry::update(const PointView& cloud, double stamp, const Pose2D& commanded) {
  OdometryEstimate e;
  e.why = refusal(stamp, commanded);
  if (!e.why.empty()) return e;
  // Blind, the robot is at an obstacle: the commands' turn is coasted for blind_turn_time, their drive not at all.
  const bool held = s_.blind_holds_position && blind(cloud);
  if (!held) blind_since_ = -1.0;
  else if (blind_since_ < 0.0) blind_since_ = stamp;
  const bool turns = held && stamp - blind_since_ < s_.blind_turn_time;
  const Pose2D step = held ? Pose2D{0.0, 0.0, turns ? commanded.yaw : 0.0} : commanded;
  const double dt = started_ ? stamp - last_stamp_ : 0.0;
  const Pose2D before = pose_;
  commanded_ = compose(commanded_, step);
  if (misses_ >= s_.lost_after) coasted_ += std::hypot(step.x, step.y);
  const bool had_map = local_->grid().tileCount() > 0;
  const InsertReport r = dt > s_.max_frame_gap ? InsertReport{} : local_->insert(cloud, liftPose(commanded_) * base_T_camera_);
  pose_ = compose(local_->mapToOdom(), commanded_);
  const Eigen::Matrix2d constraint = r.inserted ? scanConstraint(local_->lastScan(), s_.matcher.max_range) : Eigen::Matrix2d::Zero();
  e.state = shapeChecked(stateAfter(r, had_map), r, constraint);
  if (r.inserted) recent_.push_back(local_->lastScan());
  while (static_cast<int>(recent_.size()) > s_.reseed_scans) recent_.pop_front();
  addCovariance(before, step, r.match, constraint);
  manageLocalMap(e.state);
  started_ = true, last_stamp_ = stamp;
  const Pose2D moved = compose(inverse(before), pose_);
  e.v = dt > 0 ? moved.x / dt : 0.0, e.w = dt > 0 ? moved.yaw / dt : 0.0;
  e.ok = true, e.pose = pose_, e.covariance = covariance_, e.match = r.match, e.blind = held;
  e.why = r.inserted ? r.match.why : r.why.empty() ? "frame gap of " + std::to_string(dt) + " s" : r.why;
  return e;
}

// Propagates the pose covariance through the frame's motion and adds its own: small along a direction both the
// scan's shape and the match pin down, a fraction of the commanded motion along the others.
void DepthOdometry::addCovariance(const Pose2D& before, const Pose2D& motion, const MatchResult& m,
                                  const Eigen::Matrix2d& constraint) {
  const double c = std::cos(before.yaw), s = std::sin(before.yaw);
  Eigen::Matrix3d J = Eigen::Matrix3d::Identity();
  J(0, 2) = -(s * motion.x + c * motion.y);
  J(1, 2) = c * motion.x - s * motion.y;
  const double coast_xy = s_.coast_sigma_fraction * std::hypot(motion.x, motion.y) + s_.matched_sigma_xy;
  const double coast_yaw = s_.coast_sigma_fraction * std::abs(motion.yaw) + s_.matched_sigma_yaw;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(constraint);
  Eigen::Matrix2d q = Eigen::Matrix2d::Zero();
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector2d axis = eig.eigenvectors().col(k);
    const bool matcher_pins = std::abs(axis.x()) > 0.5 ? m.pinned_x : m.pinned_y;
    const bool pinned = m.ok && matcher_pins && eig.eigenvalues()[k] >= s_.degenerate_below;
    const double sigma = pinned ? s_.matched_sigma_xy : coast_xy;
    q += sigma * sigma * axis * axis.transpose();
  }
  const double syaw = m.ok ? s_.matched_sigma_yaw : coast_yaw;
  covariance_ = J * covariance_ * J.transpose();
  covariance_.topLeftCorner<2, 2>() += q;
  covariance_(2, 2) += syaw * syaw;
}

}  // namespace mapping
}  // namespace fleet_mapping
