#include "fleet_mapping/ros/exploration_node.h"

#include <geometry_msgs/PoseStamped.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>

#include "fleet_mapping/ExplorationStatus.h"
#include "fleet_mapping/common/map_file.h"
#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/exploration/explorer_params.h"
#include "fleet_mapping/ros/conversions.h"
#include "fleet_mapping/ros/exploration_markers.h"
#include "fleet_mapping/ros/params.h"

namespace fleet_mapping {
namespace {

// "<robot>/goal_pose" with the robot's name in place of <robot>.
std::string named(std::string pattern, const std::string& robot) {
  const std::string tag = "<robot>";
  for (size_t at = pattern.find(tag); at != std::string::npos; at = pattern.find(tag)) pattern.replace(at, tag.size(), robot);
  return pattern;
}

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

ExplorationNode::ExplorationNode(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh),
      pnh_(pnh),
      tf_("exploration", nh, pnh, {0.1, 3.0, 0.05, false}) {
  const ros_conv::RosParamSource params(pnh_);
  exploration::ExplorerSettings s = exploration::readExplorerSettings(params);
  params.read("explored_map", explored_map_);
  std::vector<std::string> names;
  params.read("robots", names);
  require(!names.empty(), "~robots", "list the robots to explore with, e.g. [robot1, robot2]");
  std::string base = "<robot>/base_link", goal_frame = "<robot>/map", goal_topic = "<robot>/goal_pose";
  std::string planner = "<robot>/planner_status", mission = "<robot>/mission_status", map_topic = "map";
  std::string own_map = "<robot>/map";
  for (auto [key, v] : {std::pair{"base_frame", &base}, {"goal_frame", &goal_frame}, {"goal_topic", &goal_topic},
                        {"planner_status_topic", &planner}, {"mission_status_topic", &mission}, {"map_topic", &map_topic},
                        {"robot_map_topic", &own_map}})
    params.read(key, *v);
  double rate = 1.0;
  params.read("rate_hz", rate);
  require(rate > 0.0, "~rate_hz", "must be > 0");
  s.filter.robot_radius = robotRadius(s.filter.robot_radius, names.front());
  if (s.footprint_radius == 0.0) s.footprint_radius = s.filter.robot_radius;  // where a robot stands is free
  explorer_ = std::make_unique<exploration::FleetExplorer>(s, names.size());
  robots_.resize(names.size());
  for (size_t i = 0; i < names.size(); ++i) {
    Robot& r = robots_[i];
    r.name = names[i], r.base_frame = named(base, r.name), r.goal_frame = named(goal_frame, r.name);
    r.own_map_topic = named(own_map, r.name);
    r.goal_pub = nh_.advertise<geometry_msgs::PoseStamped>(named(goal_topic, r.name), 1, true);
    r.planner_sub = nh_.subscribe<std_msgs::String>(named(planner, r.name), 5, [this, i](const std_msgs::String::ConstPtr& m) { onPlanner(i, m->data); });
    r.mission_sub = nh_.subscribe<std_msgs::String>(named(mission, r.name), 5, [this, i](const std_msgs::String::ConstPtr& m) { onMission(i, m->data); });
  }
  map_sub_ = nh_.subscribe(map_topic, 1, &ExplorationNode::onMap, this);
  status_pub_ = pnh_.advertise<ExplorationStatus>("status", 1, true);
  marker_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 1);
  timer_ = nh_.createTimer(ros::Duration(1.0 / rate), [this](const ros::TimerEvent&) { cycle(); });
  ROS_INFO("exploration: %zu robots on %s, %s frontiers, robot radius %.2f m", robots_.size(),
           map_sub_.getTopic().c_str(), s.rrt ? "RRT" : "wavefront", s.filter.robot_radius);
}

// ~robot_radius when set (>= 0); else the first robot's URDF footprint (circumscribed) plus ~safety_margin, as
// its planner takes it: frontiers the planner would refuse are not offered.
double ExplorationNode::robotRadius(double fallback, const std::string& robot) const {
  double radius = -1.0, margin = 0.05;
  pnh_.param("robot_radius", radius, radius);
  pnh_.param("safety_margin", margin, margin);
  if (radius >= 0.0) return radius;
  const auto model = ros_conv::robotModelOf(ros::NodeHandle(nh_, robot));
  if (!model) ROS_WARN("exploration: no %s/robot_description; robot radius %.2f m", robot.c_str(), fallback);
  return model ? model->footprintRadius() + margin : fallback;
}

void ExplorationNode::onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  std::string why;
  OccupancyGridData map;
  if (!ros_conv::fromOccupancyGridMsg(*msg, map, why)) {
    ROS_WARN_THROTTLE(5.0, "exploration: ignoring a bad map: %s (the last map stays)", why.c_str());
    return;
  }
  map_ = std::move(map), map_frame_ = msg->header.frame_id, have_map_ = true;
}

// The map of a robot not placed yet, in its own map frame (goal_frame).
void ExplorationNode::onOwnMap(size_t robot, const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  Robot& r = robots_[robot];
  std::string why;
  OccupancyGridData map;
  if (msg->header.frame_id != r.goal_frame) why = "its frame is '" + msg->header.frame_id + "', not " + r.goal_frame;
  if (why.empty() && ros_conv::fromOccupancyGridMsg(*msg, map, why)) {
    r.own_map = std::move(map), r.have_own_map = true;
    return;
  }
  ROS_WARN_THROTTLE(5.0, "exploration: ignoring %s's map on %s: %s", r.name.c_str(), r.own_map_topic.c_str(), why.c_str());
}

// A failure for the current goal ends it (blacklisted); "no map yet" and "no robot pose" pass.
void ExplorationNode::onPlanner(size_t robot, const std::string& status) {
  if (!explorer_->goals()[robot].has_goal || startsWith(status, "ok") || startsWith(status, "no map yet") ||
      startsWith(status, "no robot pose"))
    return;
  ROS_WARN("exploration: %s's planner refused its goal (%s); another frontier next", robots_[robot].name.c_str(),
           status.c_str());
  explorer_->goalDone(robot, true, ros::Time::now().toSec());
}

void ExplorationNode::onMission(size_t robot, const std::string& status) {
  if (!explorer_->goals()[robot].has_goal || (ros::Time::now() - robots_[robot].goal_sent).toSec() < 0.5) return;
  if (status == "at the goal") explorer_->goalDone(robot, false, ros::Time::now().toSec());
  else if (startsWith(status, "stuck")) explorer_->goalDone(robot, true, ros::Time::now().toSec());
}

// What the last cycle saw when it called the map explored; with ~explored_map set, the map it worked on is saved
// there (map_server files), to tell a frontier the cycle missed from one it refused.
void ExplorationNode::reportExplored() {
  const exploration::Explorer& e = explorer_->fleet();
  ROS_INFO("exploration: explored (no frontier left: %zu raw frontier points, %zu frontiers a robot could be sent to, "
           "%zu goals given, %zu failed, %zu wavefront sweeps found more)", e.frontierPoints().size(), e.frontiers().size(),
           explorer_->goalsGiven(), explorer_->goalsFailed(), e.sweepsThatFoundFrontiers());
  if (explored_map_.empty() || e.map().data.empty()) return;
  try {
    ROS_INFO("exploration: the map it was explored on: %s", saveMapFile(e.map(), explored_map_).c_str());
  } catch (const std::exception& ex) {
    ROS_WARN("exploration: could not save the explored map to %s: %s", explored_map_.c_str(), ex.what());
  }
}

void ExplorationNode::cycle() {
  if (!have_map_) ROS_WARN_THROTTLE(10.0, "exploration: no map on %s yet", map_sub_.getTopic().c_str());
  const auto t0 = SteadyClock::now();
  const std::vector<exploration::RobotGoal>& goals =
      explorer_->update(have_map_ ? &map_ : nullptr, robotInputs(), ros::Time::now().toSec());
  timings_.since("cycle", t0);
  for (size_t i = 0; i < goals.size(); ++i)
    if (goals[i].changed) sendGoal(i, goals[i]);
  if (explorer_->explored() && !explored_reported_) reportExplored();
  explored_reported_ = explorer_->explored();
  publishStatus();
  if (have_map_ && marker_pub_.getNumSubscribers() > 0)
    marker_pub_.publish(ros_conv::explorationMarkers(explorer_->fleet(), map_frame_, ros::Time::now()));
}

// Each robot's pose in the exploration map (placed) or, while the merger has not placed it, in its own map
// (alone, with its own map); with neither fresh it is skipped. Warned when that changes.
std::vector<exploration::FleetRobotInput> ExplorationNode::robotInputs() {
  std::vector<exploration::FleetRobotInput> in(robots_.size());
  for (size_t i = 0; i < robots_.size(); ++i) {
    Robot& r = robots_[i];
    std::string why = "no map on " + map_sub_.getTopic() + " yet";
    if (have_map_) in[i].merged = poseIn(map_frame_, r, why);
    if (!in[i].merged.available) {
      std::string own_why;
      in[i].own = poseIn(r.goal_frame, r, own_why);
      if (!in[i].own.available) why += "; " + own_why;
    }
    followOwnMap(i, !in[i].merged.available && in[i].own.available);
    if (r.have_own_map && in[i].own.available) in[i].own_map = &r.own_map;
    if (in[i].merged.available) report(r, "placed", "");
    else if (in[i].own.available) report(r, "alone", why);
    else report(r, "no pose", why);
  }
  return in;
}

exploration::RobotInput ExplorationNode::poseIn(const std::string& frame, const Robot& r, std::string& why) {
  exploration::RobotInput in;
  const auto t = tf_.latest(frame, r.base_frame, why);
  in.available = t.has_value();
  if (t) in.position = t->translation().head<2>();
  return in;
}

// A robot not placed needs its own map; once placed its map (and its subscription) are dropped.
void ExplorationNode::followOwnMap(size_t robot, bool needed) {
  Robot& r = robots_[robot];
  if (needed == static_cast<bool>(r.own_map_sub) || r.own_map_topic.empty()) return;
  if (needed) {
    r.own_map_sub = nh_.subscribe<nav_msgs::OccupancyGrid>(r.own_map_topic, 1, [this, robot](const nav_msgs::OccupancyGrid::ConstPtr& m) { onOwnMap(robot, m); });
    return;
  }
  r.own_map_sub.shutdown();
  r.own_map = OccupancyGridData{}, r.have_own_map = false;
}

void ExplorationNode::report(Robot& r, const std::string& where, const std::string& why) {
  if (where == r.where) return;
  if (where == "placed") ROS_INFO("exploration: %s is in %s: it explores with the others", r.name.c_str(), map_frame_.c_str());
  else if (where == "alone")
    ROS_WARN("exploration: %s is not placed in the map yet (%s): it explores its own map on %s", r.name.c_str(),
             why.c_str(), r.own_map_topic.c_str());
  else ROS_WARN("exploration: skipping %s: %s", r.name.c_str(), why.c_str());
  r.where = where;
}

// The approach point facing the frontier, in the robot's own map frame.
void ExplorationNode::sendGoal(size_t robot, const exploration::RobotGoal& goal) {
  Robot& r = robots_[robot];
  const std::string frame = explorer_->onOwnMap(robot) ? r.goal_frame : map_frame_;
  geometry_msgs::PoseStamped p;
  p.header = ros_conv::header(frame, ros::Time(0));
  p.pose = ros_conv::toPose({goal.approach.x(), goal.approach.y(), goal.facing});
  std::string why;
  if (auto placed = tf_.pose(p, r.goal_frame, why)) {
    geometry_msgs::PoseStamped out = *placed;
    out.header.stamp = ros::Time::now();
    r.goal_pub.publish(out);
    r.goal_sent = ros::Time::now();
    ROS_INFO("exploration: %s to (%.2f, %.2f) in %s to see the frontier at (%.2f, %.2f), gain %.1f m2, %.1f m away",
             r.name.c_str(), goal.approach.x(), goal.approach.y(), frame.c_str(), goal.frontier.x(),
             goal.frontier.y(), goal.gain, goal.distance);
  } else {
    ROS_WARN("exploration: cannot send %s its goal (%s); it is given again", r.name.c_str(), why.c_str());
    explorer_->release(robot);
  }
}

void ExplorationNode::publishStatus() {
  ExplorationStatus s;
  s.header = ros_conv::header(map_frame_, ros::Time::now());
  for (size_t i = 0; i < robots_.size(); ++i) {
    const exploration::RobotGoal& g = explorer_->goals()[i];
    RobotExploration r;
    r.robot = robots_[i].name, r.state = g.state, r.has_goal = g.has_goal;
    r.frontier = ros_conv::toPoint(g.frontier), r.approach = ros_conv::toPoint(g.approach), r.gain = g.gain, r.distance = g.distance;
    s.robots.push_back(r);
  }
  const double cell = map_.resolution * map_.resolution;
  for (int8_t v : map_.data) s.known_free_area += exploration::isFree(v) * cell, s.known_area += (v >= 0) * cell;
  s.frontiers = explorer_->fleet().frontiers().size();
  s.goals_given = explorer_->goalsGiven(), s.goals_failed = explorer_->goalsFailed();
  s.explored = explorer_->explored();
  status_pub_.publish(s);
}

}  // namespace fleet_mapping
