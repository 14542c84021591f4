#include "fleet_mapping/eval/mapping_run.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <opencv2/imgproc.hpp>

#include "fleet_mapping/common/pose_lift.h"
#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/common/stopwatch.h"
#include "fleet_mapping/planning/path_follower.h"
#include "fleet_mapping/robot/robot_model.h"
#include "fleet_mapping/sim/world_raster.h"

namespace fleet_mapping {
namespace eval {

OccupancyGridData groundTruthGrid(const sim::World& world, double resolution, double zmin, double zmax,
                                  const Pose2D& start) {
  const sim::OccupancyRaster r = sim::rasterizeWorld(world, resolution, zmin, zmax);
  cv::Mat img(r.height, r.width, CV_8U);
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) img.at<uint8_t>(y, x) = r.at(x, y) ? 255 : 0;
  cv::Mat mask = cv::Mat::zeros(r.height + 2, r.width + 2, CV_8U);
  const cv::Point seed(static_cast<int>((start.x - r.origin.x()) / resolution),
                       static_cast<int>((start.y - r.origin.y()) / resolution));
  cv::floodFill(img, mask, seed, cv::Scalar(128), nullptr, cv::Scalar(0), cv::Scalar(0), 4);
  OccupancyGridData g;
  g.width = r.width;
  g.height = r.height;
  g.resolution = resolution;
  g.origin = r.origin;
  g.data.resize(static_cast<size_t>(r.width) * r.height);
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      const uint8_t v = img.at<uint8_t>(y, x);
      g.data[static_cast<size_t>(y) * r.width + x] = v == 255 ? 100 : (v == 128 ? 0 : -1);
    }
  return g;
}

namespace {

double medianOf(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// The robot's odometry in the run: the simulator's wheels, or the depth camera fed the track commands.
class RunOdometry {
 public:
  RunOdometry(const MappingRunOptions& o, const robot::RobotModel& model) {
    if (!o.depth_odometry) return;
    mapping::DepthOdometrySettings s = o.depth;
    s.motion.track_width = model.track_width;
    s.motion.turn_slip = o.sim.base.turn_slip;
    s.motion.longitudinal_slip = o.sim.base.longitudinal_slip;
    s.motion.max_track_accel = o.sim.base.max_track_accel;
    s.map.robot_height = model.height;
    depth_ = std::make_unique<mapping::DepthOdometry>(s, model.base_T_camera);
    commands_ = std::make_unique<mapping::CommandedMotion>(s.motion);
  }
  void command(double t, double left, double right) {
    if (commands_) commands_->command(t, left, right);
  }
  // The odom pose for this frame (the wheels' when there is no depth odometry).
  Pose2D frame(const PointView& cloud, double t, const sim::SimRobot& robot, MappingRunResult& res) {
    if (!depth_) return robot.odometry.pose();
    const auto t0 = SteadyClock::now();
    const mapping::OdometryEstimate e = depth_->update(cloud, t, commands_->takeUntil(t));
    ms_.push_back(msSince(t0));
    ++res.odometry_states[mapping::toString(e.state)];
    return e.pose;
  }
  Pose2D pose(const sim::SimRobot& robot) const { return depth_ ? depth_->pose() : robot.odometry.pose(); }
  double msMedian() const { return medianOf(ms_); }

 private:
  std::unique_ptr<mapping::DepthOdometry> depth_;
  std::unique_ptr<mapping::CommandedMotion> commands_;
  std::vector<double> ms_;
};

// What drives the robot: the scripted route, or a path follower on the ground truth along the waypoints, one leg
// (straight, every 5 cm) at a time: a path that crosses itself would send the follower to its far end at once.
class RunDriver {
 public:
  RunDriver(const MappingRunOptions& o, const robot::RobotModel& model) : o_(o) {
    if (o.waypoints.size() < 2) return;
    planning::FollowerSettings fs;
    fs.track_width = model.track_width;
    follower_ = std::make_unique<planning::PathFollower>(fs);
    nextLeg();
  }
  // false once the drive is over
  bool command(double t, const Pose2D& truth, double& left, double& right) {
    if (!follower_) return o_.route.commandAt(t, left, right);
    if (t > o_.waypoint_time_limit) return false;
    const planning::FollowCommand c = follower_->step(truth, t);
    left = c.left, right = c.right;
    if (!c.done) return true;
    if (c.status != "at the goal") return false;
    if (leg_ + 1 < o_.waypoints.size()) return nextLeg(), true;
    reached_ = true;
    return false;
  }
  bool reached() const { return reached_; }

 private:
  void nextLeg() {
    const Eigen::Vector2d a = o_.waypoints[leg_], b = o_.waypoints[leg_ + 1];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.05)));
    std::vector<Eigen::Vector2d> path;
    for (int k = 0; k <= n; ++k) path.push_back(a + (b - a) * (static_cast<double>(k) / n));
    follower_->setPath(path);
    ++leg_;
  }

  const MappingRunOptions& o_;
  std::unique_ptr<planning::PathFollower> follower_;
  size_t leg_ = 0;
  bool reached_ = false;
};

}  // namespace

WallError wallErrorIn(const OccupancyGridData& map, const OccupancyGridData& truth, const Eigen::Vector2d& lo,
                      const Eigen::Vector2d& hi) {
  cv::Mat not_wall(truth.height, truth.width, CV_8U);
  for (int y = 0; y < truth.height; ++y)
    for (int x = 0; x < truth.width; ++x) not_wall.at<uint8_t>(y, x) = truth.at(x, y) == 100 ? 0 : 255;
  cv::Mat dist;
  cv::distanceTransform(not_wall, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  std::vector<double> d;
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      if (map.at(x, y) < 50) continue;
      const Eigen::Vector2d w = map.origin + map.resolution * Eigen::Vector2d(x + 0.5, y + 0.5);
      if ((w.array() < lo.array()).any() || (w.array() > hi.array()).any()) continue;
      const int tx = static_cast<int>(std::floor((w.x() - truth.origin.x()) / truth.resolution));
      const int ty = static_cast<int>(std::floor((w.y() - truth.origin.y()) / truth.resolution));
      if (tx < 0 || ty < 0 || tx >= truth.width || ty >= truth.height) continue;
      d.push_back(dist.at<float>(ty, tx) * truth.resolution);
    }
  WallError e;
  e.cells = d.size();
  if (d.empty()) return e.mean = e.p95 = std::nan(""), e;
  for (double v : d) e.mean += v / d.size();
  std::nth_element(d.begin(), d.begin() + d.size() * 95 / 100, d.end());
  e.p95 = d[d.size() * 95 / 100];
  return e;
}

MappingRunResult runMappingInSim(const sim::World& world, const MappingRunOptions& o) {
  const sim::RobotSpawn* spawn = world.findRobot(o.robot);
  require(spawn != nullptr, "robot", "'" + o.robot + "' is not in the world file");
  const robot::RobotModel model = robot::parseRobotModel(o.urdf_xml);
  mapping::MapperSettings ms = o.mapper;
  ms.robot_height = model.height;
  MappingRunResult res{mapping::Mapper(ms, o.matcher), {}, {}, 0, 0, 0, 0, 0, 0, {}, {}, 0};
  RunOdometry odometry(o, model);
  RunDriver driver(o, model);
  res.mapper.setMapToOdom(spawn->pose);  // known initial pose: the map frame is the world frame
  std::unique_ptr<mapping::LoopClosingMapper> loops;
  if (o.loop_closure) loops = std::make_unique<mapping::LoopClosingMapper>(ms, o.matcher, o.loops), loops->setMapToOdom(spawn->pose);
  sim::Simulation sim(world, o.sim);
  const size_t r = sim.addRobot(o.robot, model, spawn->pose);
  const double period = 1.0 / o.sim.camera.rate_hz;
  double next_frame = 0.0, l = 0, rr = 0;
  std::vector<double> ms_per_frame;
  size_t camera_frames = 0;
  for (double t = 0.0; driver.command(t, sim.robot(r).base.pose(), l, rr); t = sim.time()) {
    sim.commandTracks(r, l, rr);
    odometry.command(sim.time(), l, rr);
    sim.step();
    if (sim.time() + 1e-9 < next_frame) continue;
    next_frame += period;
    if (camera_frames++ % o.frame_stride != 0) continue;
    const DepthImage img = sim.renderCamera(r);
    const std::vector<Eigen::Vector3f> pts = depthToPoints(img, sim.camera().intrinsics());
    const Pose2D odom = odometry.frame(PointView::of(pts), sim.time(), sim.robot(r), res);
    const Eigen::Isometry3d odom_T_sensor = liftPose(odom) * model.base_T_camera;
    const auto t0 = SteadyClock::now();
    const mapping::InsertReport rep = loops ? loops->insert(PointView::of(pts), odom_T_sensor) : res.mapper.insert(PointView::of(pts), odom_T_sensor);
    ms_per_frame.push_back(msSince(t0));
    if (loops) {
      const mapping::LoopClosureReport& lr = loops->lastLoopReport();
      res.loop_search_ms_max = std::max(res.loop_search_ms_max, lr.search_ms);
      res.loop_optimise_ms_max = std::max(res.loop_optimise_ms_max, lr.optimise_ms);
      res.loop_render_ms_max = std::max(res.loop_render_ms_max, lr.render_ms);
      if (lr.node_added) ++res.loop_searches[lr.loop_closed ? "closed" : lr.why];
    }
    res.frames += rep.inserted;
    res.matches += rep.match.ok;
    if (!rep.match.ok && !rep.match.why.empty()) ++res.match_refusals[rep.match.why];
  }
  if (loops) res.loops_closed = loops->loopsClosed(), res.nodes = loops->nodes(), res.mapper = std::move(loops->live());
  res.reached_last_waypoint = driver.reached();
  const Pose2D truth = sim.robot(r).base.pose();
  const Pose2D estimate = compose(res.mapper.mapToOdom(), odometry.pose(sim.robot(r)));
  const Pose2D raw = compose(spawn->pose, odometry.pose(sim.robot(r)));
  res.odometry_ms_median = odometry.msMedian();
  res.final_position_error = std::hypot(estimate.x - truth.x, estimate.y - truth.y);
  res.final_yaw_error = std::abs(wrapAngle(estimate.yaw - truth.yaw));
  res.odom_position_error = std::hypot(raw.x - truth.x, raw.y - truth.y);
  res.insert_ms_median = medianOf(ms_per_frame);
  res.truth = groundTruthGrid(world, ms.resolution, ms.floor_clearance, ms.robot_height, spawn->pose);
  res.accuracy = mapping::evaluateMap(res.mapper.occupancy(), res.truth);
  return res;
}

}  // namespace eval
}  // namespace fleet_mapping
