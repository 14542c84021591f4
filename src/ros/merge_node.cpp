#include "fleet_mapping/ros/merge_node.h"

#include <std_msgs/String.h>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "fleet_mapping/common/map_changes.h"
#include "fleet_mapping/common/map_file.h"
#include "fleet_mapping/ros/conversions.h"
#include "fleet_mapping/ros/params.h"

namespace fleet_mapping {
namespace {

// "/<robot>/map" -> ^/([^/]+)/map$ (other characters literal).
std::regex topicRegex(const std::string& pattern) {
  const std::string tag = "<robot>";
  const size_t at = pattern.find(tag);
  auto literal = [](const std::string& s) { return std::regex_replace(s, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)"); };
  return std::regex("^" + literal(pattern.substr(0, at)) + "([^/]+)" + literal(pattern.substr(at + tag.size())) + "$");
}

// Every pair of grid k, for the log: matches, inliers, conflict, overlap.
std::string pairDetails(const merging::MergingPipeline& p, size_t k) {
  std::string out;
  char buf[160];
  for (const auto& pr : p.pairs())
    if (pr.i == k || pr.j == k) {
      const auto& e = pr.estimate;
      std::snprintf(buf, sizeof buf, "; pair %zu-%zu: %d matches, %d inliers, conflict %.2f, %d overlap walls", pr.i, pr.j,
                    e.matches, e.inliers, e.conflict, e.overlap_walls);
      out += buf;
    }
  return out;
}

}  // namespace

MergeNode::MergeNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  const ros_conv::RosParamSource params(pnh_);
  settings_ = merging::readMergeSettings(params);
  node_ = merging::readMergeNodeSettings(params);
  pattern_ = topicRegex(node_.map_topic_pattern);
  reference_ = node_.reference_robot;
  map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
  status_pub_ = pnh_.advertise<std_msgs::String>("status", 1, true);
  save_srv_ = pnh_.advertiseService("save_map", &MergeNode::onSave, this);
  discover_timer_ = nh_.createTimer(ros::Duration(1.0 / node_.discovery_rate), [this](const ros::TimerEvent&) { discover(); });
  merge_timer_ = nh_.createTimer(ros::Duration(1.0 / node_.merging_rate), [this](const ros::TimerEvent&) { compose(); });
  tf_timer_ = nh_.createTimer(ros::Duration(1.0 / node_.tf_rate), [this](const ros::TimerEvent&) { publishTf(); });
  ROS_INFO("map_merge: robots' maps matching '%s', %s initial poses, merged map in '%s'",
           node_.map_topic_pattern.c_str(), node_.known_init_poses ? "known" : "unknown", node_.world_frame.c_str());
  discover();
  estimator_ = std::make_unique<merging::MergingPipeline>(settings_);
  if (!node_.known_init_poses) worker_ = std::thread([this] { estimationLoop(); });
}

MergeNode::~MergeNode() {
  stop_ = true;
  if (worker_.joinable()) worker_.join();
}

void MergeNode::estimationLoop() {
  while (!stop_ && ros::ok()) {
    const ros::WallTime next = ros::WallTime::now() + ros::WallDuration(1.0 / node_.estimation_rate);
    estimate();
    while (!stop_ && ros::ok() && ros::WallTime::now() < next) ros::WallDuration(0.05).sleep();
  }
}

void MergeNode::discover() {
  ros::master::V_TopicInfo topics;
  if (!ros::master::getTopics(topics)) {
    ROS_WARN_THROTTLE(10.0, "map_merge: cannot list topics from the master");
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<std::string, std::string> found;  // robot -> topic
  for (const auto& t : topics) {
    std::smatch m;
    if (t.datatype == "nav_msgs/OccupancyGrid" && std::regex_match(t.name, m, pattern_)) found[m[1].str()] = t.name;
  }
  for (auto it = robots_.begin(); it != robots_.end();)  // robots whose map topic went away leave
    if (!found.count(it->first)) {
      ROS_INFO("map_merge: %s left (%s is gone)", it->first.c_str(), it->second.topic.c_str());
      if (it->first == reference_ && node_.reference_robot.empty()) reference_.clear();
      it = robots_.erase(it);
    } else {
      ++it;
    }
  for (const auto& [name, topic] : found) {
    if (robots_.count(name)) continue;
    Robot& r = robots_[name];
    r.topic = topic;
    r.map_frame = ros_conv::tfPrefixForNamespace("/" + name) + "map";
    const std::string robot = name;
    r.sub = nh_.subscribe<nav_msgs::OccupancyGrid>(topic, 1, [this, robot](const nav_msgs::OccupancyGrid::ConstPtr& m) { onMap(robot, m); });
    r.update_sub = nh_.subscribe<map_msgs::OccupancyGridUpdate>(
        topic + "_updates", 50, [this, robot](const map_msgs::OccupancyGridUpdate::ConstPtr& m) { onMapUpdate(robot, m); });
    if (node_.known_init_poses) {
      try {
        r.world_T_map = merging::readInitialPose(ros_conv::RosParamSource(pnh_), name);
        r.status = r.world_T_map ? "known initial pose" : "no initial pose given (initial_poses/" + name + ")";
      } catch (const std::exception& e) {
        r.status = e.what();
      }
    }
    ROS_INFO("map_merge: %s joined (%s)", name.c_str(), topic.c_str());
  }
  publishStatusLocked();
}

void MergeNode::onMap(const std::string& robot, const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  OccupancyGridData grid;
  std::string why;
  const bool good = ros_conv::fromOccupancyGridMsg(*msg, grid, why);
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = robots_.find(robot);
  if (it == robots_.end()) return;
  Robot& r = it->second;
  if (!good) {
    r.status = "bad map message: " + why + " (the last good map is kept)";
    ROS_WARN_THROTTLE(5.0, "map_merge: %s: %s", robot.c_str(), r.status.c_str());
    return;
  }
  if (!msg->header.frame_id.empty()) r.map_frame = msg->header.frame_id;
  r.grid = std::move(grid);
  r.have_grid = true;
}

// A patch of a robot's map (the mapper sends its changed tiles): into the map it has, when it fits.
void MergeNode::onMapUpdate(const std::string& robot, const map_msgs::OccupancyGridUpdate::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = robots_.find(robot);
  if (it == robots_.end() || !it->second.have_grid) return;  // the whole map comes first
  std::string why;
  if (!applyPatch(it->second.grid, ros_conv::fromOccupancyGridUpdateMsg(*msg), why))
    ROS_WARN_THROTTLE(5.0, "map_merge: %s: ignoring a map update: %s", robot.c_str(), why.c_str());
}

std::vector<std::string> MergeNode::usableRobots() const {
  std::vector<std::string> out;
  for (const auto& [name, r] : robots_)
    if (r.have_grid) out.push_back(name);
  return out;
}

void MergeNode::estimate() {
  if (node_.known_init_poses) return;
  std::vector<std::string> names;
  std::vector<OccupancyGridData> grids;
  size_t ref = 0;
  {  // a snapshot: the maps keep arriving while this thread estimates
    std::lock_guard<std::mutex> lock(mutex_);
    names = usableRobots();
    if (names.empty()) return;
    if (reference_.empty() || !robots_.count(reference_)) reference_ = names.front();
    const auto ref_it = std::find(names.begin(), names.end(), reference_);
    if (ref_it == names.end()) return;  // the reference robot has no map yet: nothing can be placed in its frame
    ref = static_cast<size_t>(ref_it - names.begin());
    for (const auto& name : names) grids.push_back(robots_[name].grid);
  }
  merging::MergingPipeline& p = *estimator_;
  const auto t0 = SteadyClock::now();
  p.feed(grids, names);
  p.estimateTransforms(ref);
  timings_.since("estimate", t0);
  std::lock_guard<std::mutex> lock(mutex_);
  // Placements count only in the reference robot's frame (the pipeline roots the largest component).
  const bool in_reference_frame = p.results()[ref].merged && p.results()[ref].reason == "global frame";
  for (size_t k = 0; k < names.size(); ++k) {
    auto it = robots_.find(names[k]);
    if (it == robots_.end()) continue;  // left while this ran
    Robot& r = it->second;
    const auto& res = p.results()[k];
    const std::string why = in_reference_frame ? res.reason : "not connected to " + names[ref] + "'s map";
    if (in_reference_frame && res.merged) {  // the grid frame is the robot's map frame: placed as it is
      const Pose2D& t = res.global_T_grid;
      if (!r.world_T_map || std::hypot(t.x - r.world_T_map->x, t.y - r.world_T_map->y) > 0.05 ||
          std::abs(wrapAngle(t.yaw - r.world_T_map->yaw)) > 0.01)
        ROS_INFO("map_merge: %s placed at (%.3f m, %.3f m, %.2f deg), %s, confidence %.2f%s", names[k].c_str(), t.x, t.y,
                 t.yaw * 180.0 / M_PI, res.reason.c_str(), res.confidence, pairDetails(p, k).c_str());
      r.world_T_map = res.global_T_grid, r.confidence = res.confidence, r.status = "merged: " + res.reason;
    } else {
      r.status = (r.world_T_map ? "kept the last good estimate; now: " : "not merged: ") + why;
    }
  }
  publishStatusLocked();
}

void MergeNode::compose() {
  std::vector<OccupancyGridData> grids;
  std::vector<std::optional<Pose2D>> poses;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& name : usableRobots()) grids.push_back(robots_[name].grid), poses.push_back(robots_[name].world_T_map);
  }
  if (grids.empty()) return;
  const auto t0 = SteadyClock::now();
  merging::MergingPipeline p(settings_);
  p.feed(grids);
  p.setTransforms(poses);
  OccupancyGridData merged = p.composeGrids();
  timings_.since("compose", t0);
  if (merged.data.empty()) {
    ROS_WARN_THROTTLE(10.0, "map_merge: nothing placed yet");
    return;
  }
  map_pub_.publish(ros_conv::toOccupancyGridMsg(merged, node_.world_frame, ros::Time::now()));
  cv::Mat overlay = merging::drawOverlay(p.placedGrids(), merged, settings_.occupied_threshold);
  std::lock_guard<std::mutex> lock(mutex_);
  overlay_ = overlay, merged_ = std::move(merged);
}

void MergeNode::publishTf() {
  const ros::Time now = ros::Time::now();
  if (now <= last_tf_stamp_) return;  // sim time: the timer can fire twice within one /clock tick
  last_tf_stamp_ = now;
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [name, r] : robots_)
    if (r.world_T_map && r.have_grid) tf_.sendTransform(ros_conv::toTransform(*r.world_T_map, node_.world_frame, r.map_frame, now));
}

void MergeNode::publishStatusLocked() {
  std::ostringstream ss;
  for (const auto& [name, r] : robots_)
    ss << name << ": " << r.status << (r.confidence > 0.0 ? " (confidence " + std::to_string(r.confidence) + ")" : "") << "\n";
  std_msgs::String m;
  m.data = ss.str();
  status_pub_.publish(m);
}

bool MergeNode::onSave(SaveMap::Request& req, SaveMap::Response& res) {
  res.success = false;
  std::lock_guard<std::mutex> lock(mutex_);
  if (merged_.data.empty()) return res.message = "no merged map yet", true;
  try {
    res.message = saveMapFile(merged_, req.path);
    res.success = cv::imwrite(req.path + "_overlay.png", overlay_);
    if (!res.success) res.message = "cannot write " + req.path + "_overlay.png";
  } catch (const std::exception& e) {
    res.message = e.what();
  }
  ROS_INFO("map_merge: save_map %s: %s", req.path.c_str(), res.message.c_str());
  return true;
}

}  // namespace fleet_mapping
