#pragma once
// Odometry from the depth camera alone (for robots without wheel encoders): each frame's band scan matched against
// a local map of the last few metres (frame-to-model), the commanded track speeds as the motion prior. The local
// map is started again, from its last scans, once the robot is `local_map_radius` from where it began, so memory
// stays bounded and the estimate drifts like an odometry. After `lost_after` frames that cannot be matched (a
// blank wall, an empty view, a view whose walls are beyond max_range) it reports lost and coasts on the commands,
// keeping its local map and matching each frame against it with wide windows (recovery_*) until one matches: a
// turn on the spot that looked into open space finds its heading again. After `recovery_frames` more, or once the
// commands moved it further than the window, it starts a new local map where it is.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <deque>
#include <memory>
#include <string>

#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/common/pose2d.h"
#include "fleet_mapping/common/point_view.h"
#include "fleet_mapping/mapping/mapper.h"

namespace fleet_mapping {
namespace mapping {

// How commanded track speeds move the base (the tracked base's slip model; calibrate on the robot).
struct TrackMotionSettings {
  double track_width = 0.4;        // m (the node reads the URDF)
  double turn_slip = 1.25;         // yaw rate = (vr - vl) (1 - longitudinal_slip) / (track_width * turn_slip)
  double longitudinal_slip = 0.03; // fraction of track speed lost to the ground
  double max_track_accel = 2.0;    // m/s^2 per track: tracks reach a new command this fast (0 = at once)
  void validate() const;
};

// The base's motion over dt at constant track speeds, in the base frame at the start.
Pose2D trackMotion(double left, double right, double dt, const TrackMotionSettings& s);

// The motion the track commands ask for between frames: fed the commands as they come (time, m/s), asked for the
// motion up to a frame's stamp. The tracks ramp towards each command at max_track_accel (a turn starts late); a
// command older than `timeout` counts as zero (the firmware stops the tracks).
class CommandedMotion {
 public:
  CommandedMotion(const TrackMotionSettings& s, double timeout = 0.5) : s_(s), timeout_(timeout) {}
  void command(double t, double left, double right);
  // The motion from the previous call (or the first command) to t, in the base frame at the start.
  Pose2D takeUntil(double t);

 private:
  void advance(double t);
  void integrateTo(double t);
  void ramp(double dt);
  TrackMotionSettings s_;
  double timeout_;
  bool commanded_ = false;
  double left_ = 0.0, right_ = 0.0, commanded_at_ = 0.0, integrated_to_ = 0.0;
  double track_left_ = 0.0, track_right_ = 0.0;  // the tracks' modelled speeds
  Pose2D motion_;
};

// The mapper's matcher with wider windows: the commands predict the motion less well than wheel odometry.
inline MatcherSettings odometryMatcher() {
  MatcherSettings m;
  m.linear_window = 0.10;
  m.angular_window = 4.0 * M_PI / 180.0;
  return m;
}

// The mapper's band and grid, with hits mapped as far as they are matched (looking through a door into a big
// room, most points lie beyond the mapper's 4 m and would never be on the local map), and recentred.
inline MapperSettings odometryMap() {
  MapperSettings m;
  m.max_range = odometryMatcher().max_range;
  m.recentre_sigmas = 2.5;  // without it a wall's estimate creeps nearer as the robot nears it: the pose runs ahead
  return m;
}

struct DepthOdometrySettings {
  MapperSettings map = odometryMap();  // the local map's band scan and grid
  MatcherSettings matcher = odometryMatcher();  // windows around the command prediction
  TrackMotionSettings motion;
  double local_map_radius = 3.0;   // m from the local map's start before a new one begins
  int reseed_scans = 8;            // the newest scans a new local map starts from
  int lost_after = 5;              // frames in a row without a match before "lost"
  double recovery_linear_window = 0.5;                // m each way: lost, frames are matched this wide
  double recovery_angular_window = 25.0 * M_PI / 180.0;  // rad each way
  double recovery_min_score = 0.5;   // a wide match must score this (the normal min_score is 0.35)
  int recovery_frames = 90;        // lost frames matched wide before a new local map is started
  double max_frame_gap = 1.0;      // s: a longer gap between frames is coasted on the commands, then lost
  double matched_sigma_xy = 0.004;       // m per frame along a direction the match pins down
  double matched_sigma_yaw = 0.002;      // rad per frame when matched
  double coast_sigma_fraction = 0.1;     // of the commanded motion per frame when not pinned (plus the matched sigma)
  double degenerate_below = 0.05;        // scanConstraint eigenvalue under which its direction is not pinned
  // A frame with no valid point at all (the camera against a wall nearer than its minimum range: a low camera
  // looking level sees the floor from ~0.5 m otherwise) coasts the commands' turn but not their translation: the
  // robot is at an obstacle. Coasting the drive instead ran the pose through walls the robot was pushing against.
  bool blind_holds_position = true;
  // And the turn only this long (s) from the first blind frame in a row, then the pose holds: a robot still blind
  // after turning that long is more likely pinned (office run q20g: robot1 against the bin for 80 s, its estimate
  // turning with the commands while it did not, no stall seen, its map smeared round).
  double blind_turn_time = 1.0;
  void validate() const;
};

// Defaults overlaid with config/depth_odometry.yaml's keys (the mapper's, matcher/..., motion/...), validated
// (in mapper_params.cpp, with the mapper's readers).
DepthOdometrySettings readDepthOdometrySettings(const ParamSource& p, DepthOdometrySettings s = {});

// How well a scan's shape pins the position: the mean of n n^T over its obstacle points' normals (each from its
// neighbours `span` bins either side), so eigenvalues are 0..1 and sum to 1. One wall in view: one is ~0, the
// direction along the wall. Points beyond max_range or next to a gap are left out.
Eigen::Matrix2d scanConstraint(const BandScan& scan, double max_range, int span = 8);
// A constraint with an eigenvalue under `below`: the scan pins one direction at most.
bool pinsOneWayOnly(const Eigen::Matrix2d& constraint, double below);

enum class OdometryState { kTracking, kDegenerate, kCoasting, kLost };
const char* toString(OdometryState s);

struct OdometryEstimate {
  bool ok = false;                 // false: the frame was refused (see why) and nothing changed
  Pose2D pose;                     // odom -> base_link
  double v = 0.0, w = 0.0;         // base velocity over the last frame (m/s, rad/s)
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // x, y, yaw in odom
  OdometryState state = OdometryState::kTracking;
  MatchResult match;
  bool blind = false;              // the frame had no valid point: the commands' translation was not coasted
  std::string why;
};

class DepthOdometry {
 public:
  DepthOdometry(const DepthOdometrySettings& s, const Eigen::Isometry3d& base_T_camera);

  // cloud in the camera frame at `stamp` (s); commanded: the motion the track commands asked for since the last
  // frame (CommandedMotion), in the base frame.
  OdometryEstimate update(const PointView& cloud, double stamp, const Pose2D& commanded);  // see blind_holds_position

  const Pose2D& pose() const { return pose_; }
  size_t localMapsStarted() const { return maps_started_; }
  size_t framesLost() const { return frames_lost_; }

 private:
  std::string refusal(double stamp, const Pose2D& step) const;
  OdometryState shapeChecked(OdometryState state, const InsertReport& r, const Eigen::Matrix2d& constraint) const;
  void manageLocalMap(OdometryState state);
  void startLocalMap(bool reseed);
  MatcherSettings recoveryMatcher() const;
  // The frame's own covariance along each direction of the scan's constraint, then propagated.
  void addCovariance(const Pose2D& before, const Pose2D& motion, const MatchResult& m, const Eigen::Matrix2d& constraint);
  OdometryState stateAfter(const InsertReport& r, bool had_map);

  DepthOdometrySettings s_;
  Eigen::Isometry3d base_T_camera_;
  std::unique_ptr<Mapper> local_;
  std::deque<BandScan> recent_;    // newest last, in the local map's (odom) frame
  Pose2D commanded_;               // dead reckoning on the commands alone
  Pose2D pose_;
  Pose2D local_start_;
  Eigen::Matrix3d covariance_ = Eigen::Matrix3d::Zero();
  double last_stamp_ = 0.0;
  double blind_since_ = -1.0;  // stamp of the first blind frame in a row (< 0: not blind)
  bool started_ = false;
  int misses_ = 0;
  double coasted_ = 0.0;           // m the commands moved it since it was lost
  size_t maps_started_ = 0, frames_lost_ = 0;
};

}  // namespace mapping
}  // namespace fleet_mapping
