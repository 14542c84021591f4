#include "fleet_mapping/eval/exploration_run.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "fleet_mapping/common/pinhole.h"
#include "fleet_mapping/common/point_view.h"
#include "fleet_mapping/common/pose_lift.h"
#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/common/stopwatch.h"
#include "fleet_mapping/eval/mapping_run.h"
#include "fleet_mapping/exploration/wavefront_frontier_detector.h"
#include "fleet_mapping/mapping/mapper.h"
#include "fleet_mapping/planning/path_follower.h"
#include "fleet_mapping/planning/wavefront_planner.h"
#include "fleet_mapping/robot/robot_model.h"

namespace fleet_mapping {
namespace eval {
namespace {

namespace fx = exploration;

struct Bot {
  size_t index;  // in the simulation
  std::unique_ptr<planning::PathFollower> follower;
  std::unique_ptr<fx::RrtFrontierDetector> local;
  bool has_goal = false, looking = false;  // looking: at the approach point, turning to face the frontier
  Eigen::Vector2d goal = Eigen::Vector2d::Zero(), approach = Eigen::Vector2d::Zero();
  double look_until = 0.0;
  double best_distance = 1e9, progress_at = 0.0, next_replan = 0.0;
  Pose2D last;
};

// The whole exploration loop's state; one cycle of frontiers and assignments every options.cycle seconds.
class Run {
 public:
  Run(const sim::World& world, const ExplorationRunOptions& o)
      : o_(o), model_(robot::parseRobotModel(o.urdf_xml)), sim_(world, o.sim), mapper_(mapperSettings(), matcher()),
        global_(o.rrt_settings), assigner_(o.assigner) {
    planning::PlannerSettings ps;
    ps.robot_radius = model_.footprintRadius() + o.safety_margin;  // circumscribed: it turns on the spot
    ps.unknown_cost = o.unknown_cost;  // paths keep to what the cameras have seen where they can
    // Paths may cross unknown cells (the planner's default), but goals are where a robot stands in known free
    // space clear of the unknown by its radius (approach points): no unseen table corners at the end of a path.
    planner_ = std::make_unique<planning::WavefrontPlanner>(ps);
    o_.filter.robot_radius = std::max(o_.filter.robot_radius, ps.robot_radius);  // frontiers the planner accepts
    fx::RrtSettings local = o.rrt_settings;
    local.reset_after_frontier = true;
    for (const std::string& name : o.robots) {
      const sim::RobotSpawn* spawn = world.findRobot(name);
      require(spawn != nullptr, "robots", "'" + name + "' is not in the world file");
      Bot b;
      b.index = sim_.addRobot(name, model_, spawn->pose);
      planning::FollowerSettings fs;
      fs.track_width = model_.track_width;
      b.follower = std::make_unique<planning::PathFollower>(fs);
      b.local = std::make_unique<fx::RrtFrontierDetector>(local);
      b.last = spawn->pose;
      bots_.push_back(std::move(b));
    }
    const Pose2D first = world.findRobot(o.robots.front())->pose;
    truth_ = groundTruthGrid(world, o.resolution, mapperSettings().floor_clearance, model_.height, first);
    reachable_ = std::count(truth_.data.begin(), truth_.data.end(), 0);
  }

  ExplorationRunResult run() {
    const double frame_period = 1.0 / o_.sim.camera.rate_hz;
    double next_frame = 0.0, next_cycle = 0.0;
    size_t frames = 0;
    int empty_cycles = 0;
    while (sim_.time() < o_.time_limit && empty_cycles < 3) {
      drive();
      sim_.step();
      if (sim_.time() + 1e-9 >= next_frame) {
        next_frame += frame_period;
        if (frames++ % o_.frame_stride == 0) mapFrames();
      }
      if (sim_.time() + 1e-9 < next_cycle) continue;
      next_cycle += o_.cycle;
      empty_cycles = cycle() || sim_.time() < 5.0 ? 0 : empty_cycles + 1;
      if (res_.final_coverage >= 0.999) break;
    }
    res_.explored = empty_cycles >= 3;
    res_.map = withSwept(mapper_.occupancy()), res_.truth = truth_;
    res_.duration = sim_.time();
    for (const Bot& b : bots_) res_.collisions += sim_.robot(b.index).collisions;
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
    for (Bot& b : bots_) {
      const Pose2D pose = sim_.robot(b.index).base.pose();
      res_.distance += std::hypot(pose.x - b.last.x, pose.y - b.last.y);
      b.last = pose;
      if (!b.has_goal) res_.idle_time += sim_.dt();
      if (b.looking) {
        look(b, pose);
        continue;
      }
      if (!b.follower->active()) {
        sim_.commandTracks(b.index, 0.0, 0.0);
        continue;
      }
      const planning::FollowCommand c = b.follower->step(pose, sim_.time());
      sim_.commandTracks(b.index, c.left, c.right);
      if (c.done && c.status == "at the goal") b.looking = true, b.look_until = sim_.time() + 8.0;
      else if (c.done) finish(b, true);
    }
  }

  // At the approach point: turn on the spot until the camera faces the frontier, then the goal is done.
  void look(Bot& b, const Pose2D& pose) {
    const double error = wrapAngle(std::atan2(b.goal.y() - pose.y, b.goal.x() - pose.x) - pose.yaw);
    if (std::abs(error) < 0.2 || sim_.time() > b.look_until) {
      sim_.commandTracks(b.index, 0.0, 0.0);
      b.looking = false;
      return finish(b, false);
    }
    const double v = std::copysign(0.15, error);  // track speeds of a slow turn in place
    sim_.commandTracks(b.index, -v, v);
  }

  void mapFrames() {
    for (const Bot& b : bots_) {
      const DepthImage img = sim_.renderCamera(b.index);
      const std::vector<Eigen::Vector3f> pts = depthToPoints(img, sim_.camera().intrinsics());
      mapper_.insert(PointView::of(pts), liftPose(sim_.robot(b.index).base.pose()) * model_.base_T_camera);
    }
  }

  // A goal reached is not given again either: what is still unknown there cannot be seen from it.
  void finish(Bot& b, bool failed) {
    assigner_.blacklist(b.goal, sim_.time());
    res_.failed_goals += failed;
    b.has_goal = false;
    b.follower->setPath({});
  }

  // Frontiers, assignments and plans; false when no robot has a goal after it.
  bool cycle() {
    const OccupancyGridData grid = withSwept(mapper_.occupancy());
    measureCoverage(grid);
    const std::vector<uint8_t> standable = fx::standableCells(grid, o_.filter.robot_radius);
    standable_known_ = fx::standableKnownCells(grid, o_.filter.robot_radius + 0.5 * grid.resolution);
    const std::vector<fx::Frontier> frontiers = fx::filterFrontiers(grid, frontierPoints(grid), o_.filter);
    std::vector<std::unique_ptr<fx::TravelDistance>> travel;
    std::vector<fx::RobotPlan> plans;
    for (Bot& b : bots_) {
      const Pose2D p = sim_.robot(b.index).base.pose();
      travel.push_back(std::make_unique<fx::TravelDistance>(grid, standable, Eigen::Vector2d(p.x, p.y)));
      plans.push_back({"", {p.x, p.y}, b.has_goal, b.goal, travel.back().get()});
      checkProgress(b, p);
    }
    const std::vector<fx::Assignment> a = assigner_.assign(approachable(grid, frontiers), plans, sim_.time());
    for (size_t i = 0; i < bots_.size(); ++i) steer(bots_[i], a[i], grid);
    // Explored: no robot has anywhere to go (no frontier, or none any robot can reach that has not failed).
    return std::any_of(a.begin(), a.end(), [](const fx::Assignment& x) { return x.has_goal; }) ||
           std::any_of(bots_.begin(), bots_.end(), [](const Bot& b) { return b.has_goal; });
  }

  // The frontiers a robot can be sent to see: each with an approach point (approach_, by frontier point).
  std::vector<fx::Frontier> approachable(const OccupancyGridData& grid, const std::vector<fx::Frontier>& frontiers) {
    std::vector<fx::Frontier> out;
    approach_.clear();
    for (const fx::Frontier& f : frontiers) {
      Eigen::Vector2d at;
      if (!fx::approachPoint(grid, standable_known_, f.point, 0.8 * o_.filter.sensor_range, at)) continue;
      out.push_back(f), approach_.push_back({f.point, at});
    }
    return out;
  }

  // Where a robot has stood is free, though its camera never sees the floor right under and before it.
  OccupancyGridData withSwept(OccupancyGridData g) {
    for (const Bot& b : bots_) {
      const Pose2D p = sim_.robot(b.index).base.pose();
      if (swept_.empty() || (swept_.back() - Eigen::Vector2d(p.x, p.y)).norm() > 0.1) swept_.emplace_back(p.x, p.y);
    }
    const double r = model_.footprintRadius();
    const int n = static_cast<int>(std::ceil(r / g.resolution));
    for (const Eigen::Vector2d& at : swept_) {
      const Eigen::Vector2i c = g.cellOf(at);
      for (int y = c.y() - n; y <= c.y() + n; ++y)
        for (int x = c.x() - n; x <= c.x() + n; ++x)
          if (g.inside(x, y) && fx::isUnknown(g.at(x, y)) && (g.centreOf({x, y}) - at).norm() <= r)
            g.data[static_cast<size_t>(y) * g.width + x] = 0;
    }
    return g;
  }

  std::vector<Eigen::Vector2d> frontierPoints(const OccupancyGridData& grid) {
    std::vector<Eigen::Vector2d> points, robots;
    for (const Bot& b : bots_) robots.emplace_back(sim_.robot(b.index).base.pose().x, sim_.robot(b.index).base.pose().y);
    if (!o_.rrt) {
      for (const fx::Frontier& f : fx::detectWavefrontFrontiers(grid, robots)) points.push_back(f.point);
      return points;
    }
    if (global_.nodes() == 0) global_.reset(grid, robots);
    const auto t0 = SteadyClock::now();
    points = global_.grow(grid, o_.global_iterations);
    res_.global_iteration_ms.push_back(msSince(t0) / o_.global_iterations);
    for (size_t i = 0; i < bots_.size(); ++i) {
      bots_[i].local->reset(grid, {robots[i]});
      const auto found = bots_[i].local->grow(grid, o_.local_iterations);
      points.insert(points.end(), found.begin(), found.end());
    }
    return points;
  }

  void measureCoverage(const OccupancyGridData& grid) {
    size_t known = 0;
    for (int y = 0; y < truth_.height; ++y)
      for (int x = 0; x < truth_.width; ++x) {
        if (truth_.at(x, y) != 0) continue;
        const Eigen::Vector2i c = grid.cellOf(truth_.centreOf({x, y}));
        known += grid.inside(c.x(), c.y()) && fx::isFree(grid.at(c.x(), c.y()));
      }
    res_.final_coverage = reachable_ ? static_cast<double>(known) / reachable_ : 0.0;
    res_.coverage.emplace_back(sim_.time(), res_.final_coverage);
    if (res_.time_to_target < 0.0 && res_.final_coverage >= o_.target_coverage) res_.time_to_target = sim_.time();
  }

  // No 0.2 m nearer its goal for no_progress_time: the goal failed.
  void checkProgress(Bot& b, const Pose2D& p) {
    if (!b.has_goal) return;
    const double d = std::hypot(b.approach.x() - p.x, b.approach.y() - p.y);
    if (d < b.best_distance - 0.2) b.best_distance = d, b.progress_at = sim_.time();
    if (sim_.time() - b.progress_at > o_.no_progress_time) finish(b, true);
  }

  void steer(Bot& b, const fx::Assignment& a, const OccupancyGridData& grid) {
    if (!a.has_goal) return;
    const bool same = b.has_goal && (a.frontier.point - b.goal).norm() < o_.assigner.goal_match;
    if (same && (b.looking || sim_.time() < b.next_replan)) return;
    const Pose2D p = sim_.robot(b.index).base.pose();
    Eigen::Vector2d approach = a.frontier.point;
    for (const auto& [frontier, at] : approach_)
      if ((frontier - a.frontier.point).norm() < 1e-9) approach = at;
    const planning::Plan plan = planner_->plan(grid, {p.x, p.y}, approach);
    if (!plan.ok()) {
      assigner_.blacklist(a.frontier.point, sim_.time()), ++res_.failed_goals;
      if (same) finish(b, false);
      return;
    }
    if (!same) b.best_distance = 1e9, b.progress_at = sim_.time(), ++res_.goals;
    b.has_goal = true, b.goal = a.frontier.point, b.approach = approach, b.next_replan = sim_.time() + 2.0;
    b.follower->setPath(plan.path);
  }

  ExplorationRunOptions o_;
  robot::RobotModel model_;
  sim::Simulation sim_;
  mapping::Mapper mapper_;
  fx::RrtFrontierDetector global_;
  fx::FrontierAssigner assigner_;
  std::unique_ptr<planning::WavefrontPlanner> planner_;
  std::vector<Bot> bots_;
  OccupancyGridData truth_;
  std::vector<Eigen::Vector2d> swept_;  // robots' positions every 0.1 m
  std::vector<uint8_t> standable_known_;  // this cycle's cells a robot may be sent to
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> approach_;  // this cycle's frontier -> approach point
  size_t reachable_ = 0;
  ExplorationRunResult res_;
};

}  // namespace

ExplorationRunResult runExplorationInSim(const sim::World& world, const ExplorationRunOptions& options) {
  return Run(world, options).run();
}

}  // namespace eval
}  // namespace fleet_mapping
