#include "fleet_mapping/ros/planner_node.h"

#include <nav_msgs/Path.h>
#include <std_msgs/String.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/costmap/distance_field.h"
#include "fleet_mapping/planning/planner_params.h"
#include "fleet_mapping/ros/conversions.h"
#include "fleet_mapping/ros/params.h"

namespace fleet_mapping {

PlannerNode::PlannerNode(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh),
      pnh_(pnh),
      tf_("planner", nh, pnh, {0.2, 1.0, 0.05, false}) {
  const ros_conv::RosParamSource params(pnh_);
  settings_ = planning::readPlannerSettings(params);
  std::string which = "circumscribed";
  params.read("radius_from_footprint", which);
  require(which == "circumscribed" || which == "inscribed", "~radius_from_footprint", "circumscribed or inscribed");
  double safety_margin = 0.05;
  params.read("safety_margin", safety_margin);
  require(safety_margin >= 0.0, "~safety_margin", "must be >= 0 m");
  settings_.robot_radius = radiusFromUrdf(settings_.robot_radius, which) + safety_margin;
  wavefront_ = std::make_unique<planning::WavefrontPlanner>(settings_);
  if (settings_.backend != "wavefront") ompl_ = std::make_unique<planning::OmplPlanner>(settings_);
  params.read("use_costmap", use_costmap_);
  std::string prefix = ros_conv::tfPrefixForNamespace(nh_.getNamespace());
  params.read("tf_prefix", prefix);
  map_frame_ = prefix + "map", base_frame_ = prefix + "base_link";
  params.read("map_frame", map_frame_);
  params.read("base_frame", base_frame_);
  params.read("replan_check", replan_check_);
  double replan_period = 2.0;
  params.read("replan_period", replan_period);
  if (replan_period > 0.0)
    replan_timer_ = nh_.createTimer(ros::Duration(replan_period), [this](const ros::TimerEvent&) { replan("periodic"); });
  path_pub_ = nh_.advertise<nav_msgs::Path>("goal_path", 1, true);
  status_pub_ = nh_.advertise<std_msgs::String>("planner_status", 1, true);
  const std::string topic = use_costmap_ ? "costmap" : "map";
  map_sub_ = nh_.subscribe(topic, 1, &PlannerNode::onMap, this);
  update_sub_ = nh_.subscribe(topic + "_updates", 50, &PlannerNode::onUpdate, this);
  goal_sub_ = nh_.subscribe("goal_pose", 1, &PlannerNode::onGoal, this);
  ROS_INFO("planner: %s on %s, robot radius %.2f m (%s), frames %s / %s", settings_.backend.c_str(),
           map_sub_.getTopic().c_str(), settings_.robot_radius, which.c_str(), map_frame_.c_str(), base_frame_.c_str());
}

// The footprint's circumscribed radius (safe to turn in place) or its inscribed one.
double PlannerNode::radiusFromUrdf(double fallback, const std::string& which) const {
  const auto m = ros_conv::robotModelOf(nh_);
  if (!m) return fallback;
  if (which == "circumscribed") return m->footprintRadius();
  double r = 1e9;
  for (const auto& p : m->footprint) r = std::min({r, std::abs(p.x()), std::abs(p.y())});
  return r;
}

void PlannerNode::onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  std::string why;
  OccupancyGridData map;
  if (!ros_conv::fromOccupancyGridMsg(*msg, map, why)) {
    ROS_WARN_THROTTLE(5.0, "planner: ignoring a bad map: %s", why.c_str());
    return;
  }
  if (map.width > costmap::kMaxFieldWidth) {  // the distance fields' limit: refused before anything changes
    ROS_WARN_THROTTLE(5.0, "planner: ignoring a map %d cells wide (at most %d); the last map stays", map.width,
                      costmap::kMaxFieldWidth);
    return;
  }
  if (use_costmap_) wavefront_->setCostmap(costmap::fromOccupancy(map));
  else wavefront_->setMap(map);
  mapChanged();
}

void PlannerNode::onUpdate(const map_msgs::OccupancyGridUpdate::ConstPtr& msg) {
  std::string why;
  const costmap::GridPatch patch = ros_conv::fromOccupancyGridUpdateMsg(*msg);
  const bool ok = use_costmap_ ? wavefront_->updateCostmap(patch, why) : wavefront_->updateMap(patch, why);
  if (!ok) {
    ROS_WARN_THROTTLE(5.0, "planner: ignoring an update of %s: %s", update_sub_.getTopic().c_str(), why.c_str());
    return;
  }
  mapChanged();
}

void PlannerNode::mapChanged() {
  if (goal_ && (path_.empty() || (replan_check_ && planning::pathBlocked(wavefront_->costmap(), path_, settings_))))
    replan(path_.empty() ? "map update, no path yet" : "the map changed along the path");
}

void PlannerNode::onGoal(const geometry_msgs::PoseStamped::ConstPtr& msg) {
  std::string why;
  if (const auto in_map = tf_.pose(*msg, map_frame_, why)) {
    goal_ = Eigen::Vector2d(in_map->pose.position.x, in_map->pose.position.y);
    const auto& q = in_map->pose.orientation;
    goal_yaw_.reset();
    if (q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w > 0.25) goal_yaw_ = ros_conv::toPose2D(in_map->pose).yaw;
  } else {
    goal_.reset();
    publish({}, "goal not in " + map_frame_ + ": " + why);
    return;
  }
  replan("new goal");
}

bool PlannerNode::robotPosition(Eigen::Vector2d& at) {
  std::string why;
  const auto t = tf_.latest(map_frame_, base_frame_, why);
  if (t) at = t->translation().head<2>();
  else publish({}, "no robot pose: " + why);
  return t.has_value();
}

void PlannerNode::replan(const std::string& why) {
  if (!goal_) return;
  if (!wavefront_->hasMap()) return publish({}, "no map yet");
  Eigen::Vector2d start;
  if (!robotPosition(start)) return;
  const auto t0 = SteadyClock::now();
  const planning::Plan plan =
      ompl_ ? ompl_->plan(wavefront_->searchGrid(), start, *goal_) : wavefront_->plan(start, *goal_);
  const double ms = msSince(t0);
  timings_.add("plan", ms);
  char status[256];
  std::snprintf(status, sizeof status, "%s (%s): %.2f m, %.1f ms", plan.message.c_str(), why.c_str(), plan.length, ms);
  publish(plan, status);
}

void PlannerNode::publish(const planning::Plan& plan, const std::string& status) {
  path_ = plan.ok() ? plan.path : std::vector<Eigen::Vector2d>{};
  nav_msgs::Path msg;
  msg.header = ros_conv::header(map_frame_, ros::Time::now());
  for (size_t i = 0; i < path_.size(); ++i) {
    geometry_msgs::PoseStamped p;
    p.header = msg.header;
    const Eigen::Vector2d d = path_[std::min(i + 1, path_.size() - 1)] - path_[i > 0 && i + 1 == path_.size() ? i - 1 : i];
    const bool last = i + 1 == path_.size() && goal_yaw_;
    p.pose = ros_conv::toPose({path_[i].x(), path_[i].y(), last ? *goal_yaw_ : std::atan2(d.y(), d.x())});
    msg.poses.push_back(p);
  }
  path_pub_.publish(msg);
  std_msgs::String s;
  s.data = status;
  status_pub_.publish(s);
  if (plan.ok()) ROS_INFO("planner: %s", status.c_str());
  else ROS_WARN("planner: %s", status.c_str());
}

}  // namespace fleet_mapping
