#include "fleet_mapping/ros/obstacle_node.h"

#include <tf2_eigen/tf2_eigen.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/infrastructure/infrastructure_params.h"
#include "fleet_mapping/ros/box_detection_conversions.h"
#include "fleet_mapping/ros/conversions.h"
#include "fleet_mapping/ros/params.h"

namespace fleet_mapping {
namespace fi = infrastructure;

ObstacleNode::ObstacleNode(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh),
      pnh_(pnh),
      tf_("obstacles", nh, pnh, {0.05, 1.0, 0.05, false}) {
  const ros_conv::RosParamSource p(pnh_);
  std::vector<std::string> names;
  double rate = 5.0;
  p.read("cameras", names);
  p.read("camera_namespace", camera_ns_);
  p.read("map_frame", map_frame_);
  p.read("rate_hz", rate);
  p.read("max_detection_age", max_age_);
  require(rate > 0.0 && rate <= 50.0, "~rate_hz", "must be in (0, 50] Hz");
  require(max_age_ > 0.0, "~max_detection_age", "must be > 0 s");
  locator_ = fi::readLocatorSettings(p);
  tracker_ = std::make_unique<fi::ObstacleTracker>(fi::readTrackerSettings(p));
  obstacles_pub_ = nh_.advertise<ObstacleArray>("obstacles", 1, true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("obstacle_markers", 1);
  for (const std::string& n : names) addCamera(n);
  if (names.empty()) discover_timer_ = nh_.createTimer(ros::Duration(2.0), [this](const ros::TimerEvent&) { discoverCameras(); });
  timer_ = nh_.createTimer(ros::Duration(1.0 / rate), [this](const ros::TimerEvent&) { cycle(); });
  obstacles_pub_.publish(ObstacleArray());  // latched: "no obstacles yet" for listeners that start now
  ROS_INFO("obstacles: %zu camera(s)%s under %s, map frame %s, %.1f Hz", cameras_.size(),
           names.empty() ? " (discovering)" : "", camera_ns_.c_str(), map_frame_.c_str(), rate);
}

void ObstacleNode::addCamera(const std::string& name) {
  if (cameras_.count(name)) return;
  Camera& c = cameras_[name];
  c.name = name;
  const std::string base = camera_ns_ + "/" + name + "/";
  c.detections_sub = nh_.subscribe<BoxDetectionArray>(base + "detections", 2, [this, name](const auto& m) {
    cameras_[name].detections = m;
  });
  c.info_sub = nh_.subscribe<sensor_msgs::CameraInfo>(base + "camera_info", 1, [this, name](const auto& m) {
    cameras_[name].info = m;
  });
}

// Every <camera_namespace>/<name>/detections topic on the master is a camera.
void ObstacleNode::discoverCameras() {
  ros::master::V_TopicInfo topics;
  if (!ros::master::getTopics(topics)) return;
  const std::string prefix = camera_ns_ + "/", suffix = "/detections";
  for (const auto& t : topics) {
    if (t.name.size() <= prefix.size() + suffix.size() || t.name.compare(0, prefix.size(), prefix) != 0 ||
        t.name.compare(t.name.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const std::string name = t.name.substr(prefix.size(), t.name.size() - prefix.size() - suffix.size());
    if (name.find('/') == std::string::npos && !cameras_.count(name)) {
      ROS_INFO("obstacles: found camera %s", name.c_str());
      addCamera(name);
    }
  }
}

// One camera's recent detections with its model; false (warned, naming it) when it cannot be used now.
bool ObstacleNode::frameOf(const Camera& c, fi::CameraFrame& frame) {
  const ros::Time now = ros::Time::now();
  if (!c.detections || (now - c.detections->header.stamp).toSec() > max_age_) return false;  // nothing recent
  std::string why;
  if (!c.info || !ros_conv::intrinsicsOf(*c.info, frame.camera.k, why)) {
    ROS_WARN_THROTTLE(10.0, "obstacles: camera %s skipped: %s", c.name.c_str(), c.info ? why.c_str() : "no CameraInfo yet");
    return false;
  }
  const auto placed = tf_.atStamp(map_frame_, c.detections->header.frame_id, c.detections->header.stamp, why);
  if (!placed) {
    ROS_WARN_THROTTLE(10.0, "obstacles: camera %s skipped: no TF %s -> %s (%s)", c.name.c_str(), map_frame_.c_str(),
                      c.detections->header.frame_id.c_str(), why.c_str());
    return false;
  }
  frame.camera.world_T_optical = *placed;
  std::string ignored;  // every reason, once per frame: one throttled line says them all
  int bad = 0;
  for (const BoxDetection& d : c.detections->detections) {
    fi::BoxObservation o;
    if (!ros_conv::keypointsOf(d, o.pixels, why)) {
      ++bad, ignored += (ignored.empty() ? "" : "; ") + d.label + ": " + why;
      continue;
    }
    o.label = d.label, o.score = std::isfinite(d.score) ? d.score : 0.0;
    frame.boxes.push_back(o);
  }
  if (bad) ROS_WARN_THROTTLE(10.0, "obstacles: camera %s: %d detection(s) ignored (%s)", c.name.c_str(), bad, ignored.c_str());
  return true;
}

void ObstacleNode::cycle() {
  std::vector<fi::CameraFrame> frames;
  for (auto& [name, c] : cameras_) {
    fi::CameraFrame f;
    if (frameOf(c, f)) frames.push_back(std::move(f));
  }
  int refused = 0;
  const std::vector<fi::LocatedBox> located = fi::locateBoxes(frames, locator_, &refused);
  if (refused) ROS_WARN_THROTTLE(10.0, "obstacles: %d box estimate(s) refused (no fit, or larger than %.1f m)", refused, locator_.max_box_size);
  std::vector<std::pair<std::string, fi::UprightBox>> estimates;
  for (const fi::LocatedBox& l : located) estimates.emplace_back(l.label, l.estimate.box);
  const ros::Time now = ros::Time::now();
  apply(tracker_->update(estimates, now.toSec()), located, now);
  publishMarkers(located, now);
}

// The map's obstacles after the changes; published whole when any.
void ObstacleNode::apply(const std::vector<fi::ObstacleChange>& changes, const std::vector<fi::LocatedBox>& located,
                         const ros::Time& now) {
  if (changes.empty()) return;
  ObstacleArray out;
  for (const fi::ObstacleChange& ch : changes) {
    const uint32_t id = static_cast<uint32_t>(ch.id);
    if (!ch.has_new) {
      ROS_INFO("obstacles: %u gone from (%.2f, %.2f)", id, ch.old_box.centre.x(), ch.old_box.centre.y());
      obstacles_.erase(id), out.removed.push_back(id);
      continue;
    }
    Obstacle& o = obstacles_[id];
    o.id = id;
    o.centre.x = ch.new_box.centre.x(), o.centre.y = ch.new_box.centre.y(), o.centre.z = ch.new_box.centre.z();
    o.size.x = ch.new_box.size.x(), o.size.y = ch.new_box.size.y(), o.size.z = ch.new_box.size.z();
    o.yaw = ch.new_box.yaw;
    o.footprint = ros_conv::toPolygonMsg(fi::footprintOf(ch.new_box));
    o.has_previous = ch.had_old;
    if (ch.had_old) o.previous_footprint = ros_conv::toPolygonMsg(fi::footprintOf(ch.old_box));
    o.changed = now;
    double best = 1e9;
    for (const fi::LocatedBox& l : located)
      if ((l.estimate.box.centre - ch.new_box.centre).norm() < best) {
        best = (l.estimate.box.centre - ch.new_box.centre).norm();
        o.label = l.label, o.cameras = l.estimate.cameras, o.from_floor = l.estimate.from_floor;
      }
    ROS_INFO("obstacles: %u (%s) %s (%.2f, %.2f) yaw %.2f, %.2f x %.2f m, %u camera(s)%s", id, o.label.c_str(),
             ch.had_old ? "moved to" : "added at", o.centre.x, o.centre.y, o.yaw, o.size.x, o.size.y, o.cameras,
             o.from_floor ? " (one camera: floor fallback)" : "");
  }
  out.header = ros_conv::header(map_frame_, now);
  for (const auto& kv : obstacles_) out.obstacles.push_back(kv.second);
  obstacles_pub_.publish(out);
}

void ObstacleNode::publishMarkers(const std::vector<fi::LocatedBox>& located, const ros::Time& now) {
  if (markers_pub_.getNumSubscribers() == 0) return;
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  out.markers.push_back(clear);
  auto box = [&](const Eigen::Vector3d& c, const Eigen::Vector3d& s, double yaw, const char* ns, int id, float r, float g,
                 float a) {
    visualization_msgs::Marker m;
    m.header = ros_conv::header(map_frame_, now);
    m.ns = ns, m.id = id, m.type = visualization_msgs::Marker::CUBE;
    m.pose.position.x = c.x(), m.pose.position.y = c.y(), m.pose.position.z = c.z();
    m.pose.orientation.z = std::sin(0.5 * yaw), m.pose.orientation.w = std::cos(0.5 * yaw);
    m.scale.x = s.x(), m.scale.y = s.y(), m.scale.z = s.z();
    m.color.r = r, m.color.g = g, m.color.b = 0.2f, m.color.a = a;
    out.markers.push_back(m);
  };
  for (const auto& [id, o] : obstacles_)
    box({o.centre.x, o.centre.y, o.centre.z}, {o.size.x, o.size.y, o.size.z}, o.yaw, "map", static_cast<int>(id), 0.9f, 0.3f, 0.8f);
  for (size_t i = 0; i < located.size(); ++i) {
    const fi::UprightBox& b = located[i].estimate.box;
    box(b.centre, b.size, b.yaw, "seen", static_cast<int>(i), 0.2f, 0.8f, 0.35f);
  }
  markers_pub_.publish(out);
}

}  // namespace fleet_mapping
