#include "fleet_mapping/eval/exploration_run.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <opencv2/imgproc.hpp>

#include "fleet_mapping/common/grid_disc.h"
#include "fleet_mapping/common/pinhole.h"
#include "fleet_mapping/common/point_view.h"
#include "fleet_mapping/common/pose_lift.h"
#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/eval/mapping_run.h"
#include "fleet_mapping/exploration/travel_distance.h"
#include "fleet_mapping/mapping/mapper.h"
#include "fleet_mapping/planning/path_follower.h"
#include "fleet_mapping/planning/wavefront_planner.h"
#include "fleet_mapping/robot/robot_model.h"

namespace fleet_mapping {
namespace eval {

// Where the centre gets to (standable cells), then the footprint round those.
OccupancyGridData drivableArea(OccupancyGridData truth, double radius, const Eigen::Vector2d& start) {
  OccupancyGridData walls = truth;
  for (int8_t& v : walls.data) v = v == 0 ? 0 : 100;
  const exploration::TravelDistance reach(walls, exploration::standableCells(walls, radius), start, 0.0);
  cv::Mat away(truth.height, truth.width, CV_8U);  // 0 where the centre can get to: the distances measure to those
  for (int y = 0; y < truth.height; ++y)
    for (int x = 0; x < truth.width; ++x) away.at<uint8_t>(y, x) = reach.reaches(x, y) ? 0 : 255;
  cv::Mat cells;
  cv::distanceTransform(away, cells, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const float n = static_cast<float>(std::ceil(radius / truth.resolution));  // the footprint in whole cells
  for (size_t i = 0; i < truth.cells(); ++i)
    if (truth.data[i] == 0 && cells.at<float>(static_cast<int>(i)) > n) truth.data[i] = -1;
  return truth;
}

namespace {

namespace fx = exploration;

struct Bot {
  size_t index;  // in the simulation
  std::unique_ptr<planning::PathFollower> follower;
  double next_replan = 0.0;
  double turned = 0.0, yaw_before = 0.0;  // the look round at the start
  Pose2D last;
};

// The simulated fleet with the explorer's cycle every options.cycle seconds; the planner and path follower stand in
// for each robot's planner and mission nodes.
class Run {
 public:
  Run(const sim::World& world, const ExplorationRunOptions& o)
      : o_(o), model_(robot::parseRobotModel(o.urdf_xml)), sim_(world, o.sim), mapper_(mapperSettings(), matcher()) {
    planning::PlannerSettings ps;
    ps.robot_radius = model_.footprintRadius() + o.safety_margin;  // circumscribed: it turns on the spot
    ps.unknown_traversable = o.unknown_traversable;
    ps.unknown_cost = o.unknown_cost;
    ps.unknown_clearance = o.unknown_clearance < 0.0 ? ps.robot_radius : o.unknown_clearance;
    planner_ = std::make_unique<planning::WavefrontPlanner>(ps);
    ps.unknown_clearance = std::min(ps.unknown_clearance, o.fallback_unknown_clearance);
    fallback_ = std::make_unique<planning::WavefrontPlanner>(ps);
    if (!o.unknown_traversable) o_.explorer.unknown_clearance = ps.unknown_clearance;  // approach points it can get to
    o_.explorer.filter.robot_radius = std::max(o_.explorer.filter.robot_radius, ps.robot_radius);
    o_.explorer.map_resolution = 0.0;  // the mapper's already
    o_.explorer.footprint_radius = model_.footprintRadius();
    explorer_ = std::make_unique<fx::Explorer>(o_.explorer, o.robots.size());
    for (const std::string& name : o.robots) {
      const sim::RobotSpawn* spawn = world.findRobot(name);
      require(spawn != nullptr, "robots", "'" + name + "' is not in the world file");
      Bot b;
      b.index = sim_.addRobot(name, model_, spawn->pose);
      planning::FollowerSettings fs;
      fs.track_width = model_.track_width;
      b.follower = std::make_unique<planning::PathFollower>(fs);
      b.last = spawn->pose, b.yaw_before = spawn->pose.yaw;
      if (o.look_around_speed <= 0.0) b.turned = 2.0 * M_PI;
      bots_.push_back(std::move(b));
    }
    const Pose2D first = world.findRobot(o.robots.front())->pose;
    truth_ = drivableArea(groundTruthGrid(world, o.resolution, mapperSettings().floor_clearance, model_.height, first),
                          model_.footprintRadius(), {first.x, first.y});
  }

  ExplorationRunResult run() {
    const double frame_period = 1.0 / o_.sim.camera.rate_hz;
    double next_frame = 0.0, next_cycle = 0.0;
    size_t frames = 0;
    while (sim_.time() < o_.time_limit && !explorer_->explored()) {
      drive();
      sim_.step();
      if (sim_.time() + 1e-9 >= next_frame) {
        next_frame += frame_period;
        if (frames++ % o_.frame_stride == 0) mapFrames();
      }
      if (sim_.time() + 1e-9 < next_cycle) continue;
      next_cycle += o_.cycle;
      cycle();
      if (res_.final_coverage >= 0.999) break;
    }
    res_.explored = explorer_->explored();
    res_.map = explorer_->map(), res_.truth = truth_;
    res_.duration = sim_.time();
    res_.goals = explorer_->goalsGiven(), res_.failed_goals = explorer_->goalsFailed();
    for (const Bot& b : bots_)
      res_.collisions += sim_.robot(b.index).collisions, res_.robot_contacts += sim_.robot(b.index).robot_contacts;
    return res_;
  }

 private:
  mapping::MapperSettings mapperSettings() const {
    mapping::MapperSettings s;
    s.resolution = o_.resolution;
    s.robot_height = model_.height;
    return s;
  }
  static mapping::MatcherSettings matcher() {
    mapping::MatcherSettings m;
    m.enabled = false;  // poses are the truth
    return m;
  }

  void drive() {
    for (size_t i = 0; i < bots_.size(); ++i) {
      Bot& b = bots_[i];
      const Pose2D pose = sim_.robot(b.index).base.pose();
      res_.distance += std::hypot(pose.x - b.last.x, pose.y - b.last.y);
      b.last = pose;
      if (!explorer_->goals()[i].has_goal) res_.idle_time += sim_.dt();
      if (b.turned < 2.0 * M_PI) {  // first a look all round: the camera's cone leaves the robot's sides unseen
        b.turned += std::abs(wrapAngle(pose.yaw - b.yaw_before)), b.yaw_before = pose.yaw;
        sim_.commandTracks(b.index, -o_.look_around_speed, o_.look_around_speed);
        continue;
      }
      if (!b.follower->active()) {
        sim_.commandTracks(b.index, 0.0, 0.0);
        continue;
      }
      const planning::FollowCommand c = b.follower->step(pose, sim_.time());
      if (yields(i)) {  // right of way to the robot ahead: wait (the follower's stall clock runs on)
        sim_.commandTracks(b.index, 0.0, 0.0);
        continue;
      }
      sim_.commandTracks(b.index, c.left, c.right);
      if (c.done) explorer_->goalDone(i, c.status != "at the goal", sim_.time()), b.follower->setPath({});
    }
  }

  void mapFrames() {
    for (const Bot& b : bots_) {
      const DepthImage img = sim_.renderCamera(b.index);
      const std::vector<Eigen::Vector3f> pts = depthToPoints(img, sim_.camera().intrinsics());
      mapper_.insert(PointView::of(pts), liftPose(sim_.robot(b.index).base.pose()) * model_.base_T_camera);
    }
  }

  // Traffic rule: a robot waits while one listed before it is within yield_distance ahead of it.
  bool yields(size_t i) const {
    const Pose2D& p = bots_[i].last;
    for (size_t j = 0; j < i; ++j) {
      const Eigen::Vector2d d(bots_[j].last.x - p.x, bots_[j].last.y - p.y);
      if (d.norm() < o_.yield_distance && d.dot(Eigen::Vector2d(std::cos(p.yaw), std::sin(p.yaw))) > 0.0) return true;
    }
    return false;
  }

  // The map a robot plans on: the others' footprints as obstacles (the fleet shares its poses).
  OccupancyGridData withOthers(OccupancyGridData g, size_t i) const {
    for (size_t j = 0; j < bots_.size(); ++j)
      if (j != i)
        forEachCellWithin(g, {bots_[j].last.x, bots_[j].last.y}, model_.footprintRadius(),
                          [&g](int x, int y) { g.data[static_cast<size_t>(y) * g.width + x] = 100; });
    return g;
  }

  // The explorer's cycle on the map with where robots stood; new goals planned, kept ones replanned now and then.
  void cycle() {
    std::vector<fx::RobotInput> in;
    for (const Bot& b : bots_) in.push_back({{b.last.x, b.last.y}, true});
    const std::vector<fx::RobotGoal>& goals = explorer_->update(mapper_.occupancy(), in, sim_.time());
    const OccupancyGridData& grid = explorer_->map();  // with where the robots stood
    measureCoverage(grid);
    if (o_.explorer.rrt) res_.global_iteration_ms.push_back(explorer_->lastGlobalStepMs());
    for (size_t i = 0; i < bots_.size(); ++i) steer(i, goals[i], grid);
  }

  void steer(size_t i, const fx::RobotGoal& goal, const OccupancyGridData& grid) {
    Bot& b = bots_[i];
    if (!goal.has_goal) return b.follower->setPath({});
    if (b.turned < 2.0 * M_PI) return;  // still looking round: planned after
    if (!goal.changed && sim_.time() < b.next_replan) return;
    b.next_replan = sim_.time() + o_.replan_period;
    OccupancyGridData shared;  // only with other robots: a lone robot plans on grid itself, not a copy
    const OccupancyGridData& map = bots_.size() > 1 ? (shared = withOthers(grid, i)) : grid;
    planning::Plan plan = planner_->plan(map, {b.last.x, b.last.y}, goal.approach);
    if (!plan.ok()) plan = fallback_->plan(map, {b.last.x, b.last.y}, goal.approach);  // a door not seen whole yet
    if (!plan.ok()) return explorer_->goalDone(i, true, sim_.time()), b.follower->setPath({});
    b.follower->setPath(plan.path, goal.facing);
  }

  void measureCoverage(const OccupancyGridData& grid) {
    res_.final_coverage = coverageOf(truth_, grid);
    res_.coverage.emplace_back(sim_.time(), res_.final_coverage);
    if (res_.time_to_target < 0.0 && res_.final_coverage >= o_.target_coverage) res_.time_to_target = sim_.time();
  }

  ExplorationRunOptions o_;
  robot::RobotModel model_;
  sim::Simulation sim_;
  mapping::Mapper mapper_;
  std::unique_ptr<fx::Explorer> explorer_;
  std::unique_ptr<planning::WavefrontPlanner> planner_, fallback_;
  std::vector<Bot> bots_;
  OccupancyGridData truth_;
  ExplorationRunResult res_;
};

}  // namespace

double coverageOf(const OccupancyGridData& truth, const OccupancyGridData& map) {
  size_t free = 0, known = 0;
  for (int y = 0; y < truth.height; ++y)
    for (int x = 0; x < truth.width; ++x) {
      if (truth.at(x, y) != 0) continue;
      ++free;
      const Eigen::Vector2i c = map.cellOf(truth.centreOf({x, y}));
      known += map.inside(c.x(), c.y()) && fx::isFree(map.at(c.x(), c.y()));
    }
  return free ? static_cast<double>(known) / free : 0.0;
}

ExplorationRunResult runExplorationInSim(const sim::World& world, const ExplorationRunOptions& options) {
  return Run(world, options).run();
}

}  // namespace eval
}  // namespace fleet_mapping
