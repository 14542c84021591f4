#include "fleet_mapping/ros/fleet_monitor_node.h"

#include <ros/serialization.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <sstream>

#include "fleet_mapping/SaveMap.h"
#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/eval/exploration_run.h"
#include "fleet_mapping/fleet_run/run_figures.h"
#include "fleet_mapping/eval/mapping_run.h"
#include "fleet_mapping/ros/conversions.h"
#include "fleet_mapping/ros/params.h"
#include "fleet_mapping/sim/world_loader.h"

namespace fleet_mapping {

namespace {

// The free area of the world the first robot can drive over from its spawn point, on the report's grid and band
// (coverage's denominator; radius 0: every free cell joined to it).
double reachableFreeArea(const std::string& world_path, double radius) {
  const sim::World world = sim::loadWorldFile(world_path);
  if (world.robots.empty()) throw SettingsError("~world: " + world_path + " has no robots");
  const fleet_run::ScoringSettings s;
  const Pose2D start = world.robots.front().pose;
  const OccupancyGridData truth = eval::drivableArea(eval::groundTruthGrid(world, s.resolution, s.band_low, s.band_high, start),
                                                     radius, {start.x, start.y});
  size_t free = 0;
  for (int8_t v : truth.data) free += v == 0;
  return free * s.resolution * s.resolution;
}

std::string substitute(const std::string& pattern, const std::string& robot) {
  return std::regex_replace(pattern, std::regex("<robot>"), robot);
}

}  // namespace

FleetMonitorNode::FleetMonitorNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  const ros_conv::RosParamSource params(pnh_);
  std::vector<std::string> robots;
  std::string world;
  double progress_period = 5.0;
  params.read("robots", robots);
  params.read("results_dir", results_dir_);
  params.read("map_frame", map_frame_);
  params.read("time_limit", time_limit_);
  params.read("warm_up", warm_up_);
  params.read("progress_period", progress_period);
  require(!robots.empty(), "~robots", "must name at least one robot");
  require(!results_dir_.empty(), "~results_dir", "required");
  std::error_code made;  // the results go where asked, a new directory too
  std::filesystem::create_directories(results_dir_, made);
  require(!made, "~results_dir", "cannot be made: " + made.message());
  require(time_limit_ > 0.0 && warm_up_ >= 0.0 && progress_period > 0.0, "~time_limit", "time limit, warm-up and progress period must be > 0");
  if (!params.get("world", world)) throw SettingsError("~world: required (the world file, for the reachable free area)");
  const auto model = ros_conv::robotModelOf(ros::NodeHandle(nh_, robots.front()));
  if (!model) ROS_WARN("fleet_monitor: no %s/robot_description: coverage counts every free cell", robots.front().c_str());
  reachable_free_m2_ = reachableFreeArea(world, model ? model->footprintRadius() : 0.0);
  for (const auto& r : robots) subscribeRobot(r);
  subs_.push_back(nh_.subscribe("/tf", 200, &FleetMonitorNode::onTf, this));
  subs_.push_back(nh_.subscribe("/map_merge/status", 10, &FleetMonitorNode::onMergeStatus, this));
  subs_.push_back(nh_.subscribe("/exploration/status", 10, &FleetMonitorNode::onExploration, this));
  sample_timer_ = nh_.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { sample(); });
  progress_timer_ = nh_.createWallTimer(ros::WallDuration(progress_period), [this](const ros::WallTimerEvent&) {
    if (!start_.isZero()) std::printf("%s\n", fleet_run::progressLine(log_, elapsed()).c_str()), std::fflush(stdout);
  });
  load_timer_ = nh_.createWallTimer(ros::WallDuration(5.0), [this](const ros::WallTimerEvent&) {
    loads_.add((ros::WallTime::now() - wall_start_).toSec(), fleet_run::readRosProcesses());
    watchStageTimings();
  });
  wall_start_ = ros::WallTime::now();
  ROS_INFO("fleet_monitor: %zu robots, reachable free area %.1f m2, time limit %.0f s; results in %s", robots.size(),
           reachable_free_m2_, time_limit_, results_dir_.c_str());
}

void FleetMonitorNode::watchStageTimings() {
  ros::master::V_TopicInfo topics;
  if (!ros::master::getTopics(topics)) return;
  const std::string suffix = "/stage_timings";
  for (const auto& t : topics) {
    const bool timings = t.datatype == "diagnostic_msgs/DiagnosticArray" && t.name.size() > suffix.size() &&
                         t.name.compare(t.name.size() - suffix.size(), suffix.size(), suffix) == 0;
    if (timings && timing_topics_.insert(t.name).second)
      subs_.push_back(nh_.subscribe(t.name, 10, &FleetMonitorNode::onStageTimings, this));
  }
}

void FleetMonitorNode::onStageTimings(const diagnostic_msgs::DiagnosticArray::ConstPtr& msg) {
  for (const auto& s : msg->status) {
    StageSummary period;
    for (const auto& kv : s.values) {
      char* end = nullptr;
      const double v = std::strtod(kv.value.c_str(), &end);
      if (end == kv.value.c_str()) continue;  // not a number: not a timing
      if (kv.key == "median_ms") period.median_ms = v;
      else if (kv.key == "max_ms") period.max_ms = v;
      else if (kv.key == "count" && v >= 0.0) period.count = static_cast<size_t>(v);
    }
    stages_.add(s.hardware_id, s.name, period);
  }
}

void FleetMonitorNode::subscribeRobot(const std::string& robot) {
  watched_[robot];
  log_.robots[robot];
  subs_.push_back(nh_.subscribe<geometry_msgs::PoseStamped>(robot + "/ground_truth/pose", 5, [this, robot](const auto& m) {
    watched_[robot].truth = *m, watched_[robot].have_truth = true;
  }));
  subs_.push_back(nh_.subscribe<std_msgs::UInt32>(robot + "/ground_truth/collisions", 5, [this, robot](const auto& m) {
    log_.robots[robot].collisions = m->data;
  }));
  subs_.push_back(nh_.subscribe<visualization_msgs::MarkerArray>(robot + "/map_objects", 2, [this, robot](const auto& m) {
    unsigned n = 0;
    for (const auto& k : m->markers) n += k.action == visualization_msgs::Marker::ADD;
    log_.robots[robot].objects = n;
  }));
  std::vector<std::string> sent{"<robot>/map", "<robot>/map_updates", "<robot>/map_metadata", "<robot>/map_objects",
                                "<robot>/mission_status", "<robot>/planner_status"};
  std::vector<std::string> received{"<robot>/goal_pose"};
  pnh_.param("sent_topics", sent, sent);
  pnh_.param("received_topics", received, received);
  for (const auto& t : sent) countBytes(robot, true, substitute(t, robot));
  for (const auto& t : received) countBytes(robot, false, substitute(t, robot));
}

// What crosses the network between a robot and the base station, counted once the warm-up is over.
void FleetMonitorNode::countBytes(const std::string& robot, bool sent, const std::string& topic) {
  subs_.push_back(nh_.subscribe<topic_tools::ShapeShifter>(topic, 100, [this, robot, sent](const auto& m) {
    if (start_.isZero() || elapsed() < warm_up_) return;
    (sent ? watched_[robot].sent : watched_[robot].received) += m->size();
  }));
}

// TF is one topic for the fleet: each transform counts for the robot whose frames it joins (its prefix).
void FleetMonitorNode::onTf(const tf2_msgs::TFMessage::ConstPtr& msg) {
  if (start_.isZero() || elapsed() < warm_up_) return;
  for (const auto& t : msg->transforms)
    for (auto& [robot, w] : watched_)
      if (t.child_frame_id.rfind(robot + "/", 0) == 0) {
        const bool from_base = t.header.frame_id == map_frame_;  // the merger's map -> <robot>/map
        (from_base ? w.received : w.sent) += ros::serialization::serializationLength(t);
      }
}

void FleetMonitorNode::onMergeStatus(const std_msgs::String::ConstPtr& msg) {
  static const std::regex line("^(\\w+): .*?(\\(confidence ([0-9.]+)\\))?$");
  std::smatch m;
  std::stringstream ss(msg->data);
  for (std::string l; std::getline(ss, l);)
    if (std::regex_match(l, m, line) && watched_.count(m[1]) && m[3].matched) watched_[m[1]].confidence = std::stod(m[3]);
}

void FleetMonitorNode::onExploration(const ExplorationStatus::ConstPtr& msg) {
  for (const auto& r : msg->robots)
    if (log_.robots.count(r.robot)) log_.robots[r.robot].state = r.state;
  if (start_.isZero()) return;
  const double t = elapsed();
  log_.coverage.push_back({t, msg->known_free_area, std::min(1.0, msg->known_free_area / reachable_free_m2_)});
  if (msg->explored && !finished_) finish("explored");
}

double FleetMonitorNode::elapsed() const { return (ros::Time::now() - start_).toSec(); }

void FleetMonitorNode::sample() {
  if (start_.isZero()) start_ = ros::Time::now();  // the first tick of the clock
  const double t = elapsed();
  for (auto& [robot, w] : watched_) {
    samplePlacement(robot, w, t);
    if (!w.have_truth) continue;
    const Pose2D p = ros_conv::toPose2D(w.truth.pose);
    log_.poses.push_back({t, robot, p.x, p.y, p.yaw});
  }
  if (t >= time_limit_ && !finished_) finish("time limit");
}

// Placed: the merger's TF joins the merged map to the robot's map.
void FleetMonitorNode::samplePlacement(const std::string& robot, Watched& w, double t) {
  const bool placed = tf_buffer_.canTransform(map_frame_, robot + "/map", ros::Time(0));
  if (placed == w.placed) return;
  w.placed = placed;
  log_.placements.push_back({t, robot, placed, w.confidence});
  std::printf("t %4.0f s  %s %s the merged map%s\n", t, robot.c_str(), placed ? "placed in" : "dropped from",
              w.confidence > 0.0 ? (" (confidence " + std::to_string(w.confidence).substr(0, 4) + ")").c_str() : "");
}

// Where the merger put the robot's map frame in the merged map at the end (the report scores it against the truth).
void FleetMonitorNode::recordPlacement(const std::string& robot, fleet_run::RobotRecord& r) {
  try {
    const Pose2D p = ros_conv::toPose2D(tf_buffer_.lookupTransform(map_frame_, robot + "/map", ros::Time(0)).transform);
    r.placed = true, r.placed_x = p.x, r.placed_y = p.y, r.placed_yaw = p.yaw;
  } catch (const tf2::TransformException&) {
    r.placed = false;
  }
}

void FleetMonitorNode::finish(const std::string& reason) {
  finished_ = true;
  const double t = elapsed(), span = std::max(1.0, t - warm_up_);
  log_.duration = t, log_.end_reason = reason;
  log_.wall_minutes = (ros::WallTime::now() - wall_start_).toSec() / 60.0;
  log_.node_loads = loads_.loads();
  log_.stages = stages_.timings();
  for (auto& [robot, w] : watched_) {
    log_.robots[robot].bytes_sent = w.sent / span, log_.robots[robot].bytes_received = w.received / span;
    recordPlacement(robot, log_.robots[robot]);
  }
  std::printf("%s\nrun ended (%s) after %.0f s of sim time, %.1f min wall\n", fleet_run::progressLine(log_, t).c_str(),
              reason.c_str(), t, log_.wall_minutes);
  saveMaps();
  try {
    fleet_run::writeRunLog(log_, results_dir_);
  } catch (const std::exception& e) {
    ROS_ERROR("fleet_monitor: %s", e.what());
  }
  ros::shutdown();
}

// The merged map and each robot's, as map_server files in the results directory.
void FleetMonitorNode::saveMaps() {
  std::vector<std::pair<std::string, std::string>> calls{{"/map_merge/save_map", results_dir_ + "/merged_map"}};
  for (const auto& [robot, w] : watched_) calls.push_back({"/" + robot + "/mapper/save_map", results_dir_ + "/" + robot + "_map"});
  for (const auto& [service, path] : calls) {
    SaveMap srv;
    srv.request.path = path;
    if (!ros::service::call(service, srv) || !srv.response.success)
      ROS_ERROR("fleet_monitor: %s failed: %s", service.c_str(), srv.response.message.c_str());
  }
}

}  // namespace fleet_mapping
