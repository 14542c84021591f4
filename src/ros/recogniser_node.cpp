#include "fleet_mapping/ros/recogniser_node.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <visualization_msgs/MarkerArray.h>

#include <cstdio>

#include "fleet_mapping/MapObject.h"
#include "fleet_mapping/recognition/recogniser_params.h"
#include "fleet_mapping/ros/conversions.h"
#include "fleet_mapping/ros/params.h"

namespace fleet_mapping {
namespace {

visualization_msgs::Marker box(int id, const std::string& ns, const std::string& frame, const ros::Time& stamp,
                               const Eigen::Vector3d& centre, const Eigen::Vector3d& size, float r, float g, float b) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame, m.header.stamp = stamp, m.ns = ns, m.id = id;
  m.type = visualization_msgs::Marker::CUBE, m.action = visualization_msgs::Marker::ADD;
  m.pose.position.x = centre.x(), m.pose.position.y = centre.y(), m.pose.position.z = centre.z();
  m.pose.orientation.w = 1.0;
  m.scale.x = std::max(0.02, size.x()), m.scale.y = std::max(0.02, size.y()), m.scale.z = std::max(0.02, size.z());
  m.color.r = r, m.color.g = g, m.color.b = b, m.color.a = 0.6f;
  m.lifetime = ros::Duration(2.0);
  return m;
}

}  // namespace

RecogniserNode::RecogniserNode(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh),
      pnh_(pnh),
      tf_("recogniser", nh, pnh, {0.2, 1.0, 0.05, false}) {
  const ros_conv::RosParamSource params(pnh_);
  seg_ = recognition::readSegmentationSettings(params);
  desc_ = recognition::readDescriptorSettings(params);
  beliefs_ = std::make_unique<recognition::BeliefFilter>(recognition::readBeliefSettings(params));
  library_dir_ = pnh_.param<std::string>("library_dir", "objects");
  const std::string& library = library_dir_;
  library_ = std::make_unique<recognition::SignatureLibrary>(library);
  for (const auto& p : library_->problems()) ROS_WARN("recogniser: skipped %s", p.c_str());
  map_frame_ = ros_conv::tfPrefixForNamespace(nh_.getNamespace()) + "map";
  params.read("map_frame", map_frame_);
  params.read("motion_threshold", motion_threshold_);
  params.read("motion_timeout", motion_timeout_);
  params.read("min_period", min_period_);
  params.read("high_belief", high_belief_);
  // One cloud per min_period, and none while moving: a 640x480 cloud is ~10 MB, and at 15 Hz receiving them
  // all costs a core even when they are dropped.
  frame_timer_ = nh_.createTimer(ros::Duration(min_period_), [this](const ros::TimerEvent&) { askForFrame(); });
  left_sub_ = nh_.subscribe<std_msgs::Float32>("robot/motor/left/speed", 5, [this](const auto& m) { left_ = m->data, last_motor_ = ros::Time::now(); });
  right_sub_ = nh_.subscribe<std_msgs::Float32>("robot/motor/right/speed", 5, [this](const auto& m) { right_ = m->data, last_motor_ = ros::Time::now(); });
  objects_pub_ = nh_.advertise<MapObject>("objects_in", 10);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("recognised_objects", 2);
  timings_pub_ = pnh_.advertise<diagnostic_msgs::DiagnosticArray>("timings", 2);
  click_sub_ = nh_.subscribe(pnh_.param<std::string>("select_point_topic", "/clicked_point"), 5, &RecogniserNode::onClicked, this);
  services_.push_back(pnh_.advertiseService("list_clusters", &RecogniserNode::onList, this));
  services_.push_back(pnh_.advertiseService<std_srvs::Trigger::Request, std_srvs::Trigger::Response>(
      "select_next", [this](auto&, auto& res) { return onSelect(+1, res); }));
  services_.push_back(pnh_.advertiseService<std_srvs::Trigger::Request, std_srvs::Trigger::Response>(
      "select_previous", [this](auto&, auto& res) { return onSelect(-1, res); }));
  services_.push_back(pnh_.advertiseService("record", &RecogniserNode::onRecord, this));
  services_.push_back(pnh_.advertiseService("delete_object", &RecogniserNode::onDelete, this));
  services_.push_back(pnh_.advertiseService("reload", &RecogniserNode::onReload, this));
  ROS_INFO("recogniser: library %s (%zu views of %zu objects, threshold %.3f), map frame %s", library.c_str(),
           library_->views().size(), library_->objects().size(), library_->threshold(), map_frame_.c_str());
}

bool RecogniserNode::moving() const {
  if ((ros::Time::now() - last_motor_).toSec() > motion_timeout_) return false;  // no commands: standing
  return std::abs(left_) > motion_threshold_ || std::abs(right_) > motion_threshold_;
}

void RecogniserNode::askForFrame() {
  if (moving()) return cloud_sub_.shutdown(), publishTimings({}, "paused: the robot is moving");
  if (!cloud_sub_) cloud_sub_ = nh_.subscribe("camera/depth/points", 1, &RecogniserNode::onCloud, this);
}

void RecogniserNode::onCloud(const sensor_msgs::PointCloud2::ConstPtr& msg) {
  cloud_sub_.shutdown();  // until the timer asks for the next frame
  if (moving()) return publishTimings({}, "paused: the robot is moving");
  PointView view;
  std::string why;
  if (!ros_conv::pointViewOf(*msg, view, why)) {
    ROS_WARN_THROTTLE(5.0, "recogniser: bad cloud: %s", why.c_str());
    return publishTimings({}, "bad cloud: " + why);
  }
  recognition::Cloud cloud;
  cloud.width = static_cast<int>(msg->width), cloud.height = static_cast<int>(msg->height);
  cloud.points.resize(view.count);
  for (size_t i = 0; i < view.count; ++i) cloud.points[i] = view.at(i);
  last_ = recognition::recogniseFrame(cloud, seg_, desc_, *library_);
  last_camera_frame_ = msg->header.frame_id;
  const int kept = nearestDetection(selected_at_, kKeepSelection);  // the selected cluster in the new frame
  selected_ = kept >= 0 ? kept : 0;
  if (!last_.detections.empty()) selected_at_ = last_.detections[selected_].centroid;
  place(last_, msg->header.frame_id, msg->header.stamp);
  publishMarkers(msg->header.frame_id, msg->header.stamp);
  publishTimings(last_, last_.status);
}

void RecogniserNode::place(const recognition::FrameResult& frame, const std::string& camera, const ros::Time& stamp) {
  std::string why;
  const auto placed = tf_.atStamp(map_frame_, camera, stamp, why);
  if (!placed) {
    ROS_WARN_THROTTLE(5.0, "recogniser: no %s -> %s at the cloud's time: %s", camera.c_str(), map_frame_.c_str(), why.c_str());
    return;
  }
  const Eigen::Isometry3d& map_T_camera = *placed;
  std::vector<recognition::Observation> seen;
  for (const auto& d : frame.detections)
    if (d.match.known) seen.push_back({d.match.object, map_T_camera * recognition::objectCentre(d), d.match.confidence});
  beliefs_->update(seen);
  for (const auto& p : beliefs_->places()) {
    MapObject o;
    o.name = p.best(), o.belief = static_cast<float>(p.weight());
    o.pose.header.frame_id = map_frame_, o.pose.header.stamp = stamp;
    o.pose.pose.position.x = p.position.x(), o.pose.pose.position.y = p.position.y(), o.pose.pose.position.z = p.position.z();
    o.pose.pose.orientation.w = 1.0;
    objects_pub_.publish(o);
  }
}

void RecogniserNode::publishMarkers(const std::string& camera, const ros::Time& stamp) {
  visualization_msgs::MarkerArray out;
  for (size_t k = 0; k < last_.detections.size(); ++k) {  // clusters in view; the selected one yellow
    const auto& d = last_.detections[k];
    const bool sel = static_cast<int>(k) == selected_;
    out.markers.push_back(box(static_cast<int>(k), "clusters", camera, stamp, d.centroid.cast<double>(),
                              d.extent.cast<double>(), sel ? 1.0f : 0.3f, sel ? 1.0f : 0.3f, sel ? 0.0f : 1.0f));
  }
  for (const auto& p : beliefs_->places()) {  // places: green when believed, red when not yet
    const bool high = p.weight() >= high_belief_;
    auto m = box(p.id, "places", map_frame_, stamp, p.position, Eigen::Vector3d(0.15, 0.15, 0.15), high ? 0.0f : 1.0f, high ? 1.0f : 0.0f, 0.0f);
    m.lifetime = ros::Duration(0);
    out.markers.push_back(m);
    auto t = m;
    t.ns = "labels", t.type = visualization_msgs::Marker::TEXT_VIEW_FACING, t.pose.position.z += 0.2, t.scale.z = 0.1;
    char label[96];
    std::snprintf(label, sizeof label, "%s %.2f", p.best().c_str(), p.weight());
    t.text = label, t.color.a = 1.0f;
    out.markers.push_back(t);
  }
  markers_pub_.publish(out);
}

void RecogniserNode::publishTimings(const recognition::FrameResult& f, const std::string& state) {
  diagnostic_msgs::DiagnosticArray a;
  a.header.stamp = ros::Time::now();
  diagnostic_msgs::DiagnosticStatus s;
  s.name = "recogniser", s.message = state, s.level = diagnostic_msgs::DiagnosticStatus::OK;
  auto kv = [&](const std::string& k, double v) {
    diagnostic_msgs::KeyValue x;
    x.key = k, x.value = std::to_string(v);
    s.values.push_back(x);
  };
  kv("filter_ms", f.times.filter_ms), kv("downsample_ms", f.times.downsample_ms), kv("planes_ms", f.times.planes_ms);
  kv("clusters_ms", f.times.clusters_ms), kv("describe_ms", f.describe_ms), kv("match_ms", f.match_ms), kv("total_ms", f.total_ms);
  kv("clusters", static_cast<double>(f.detections.size()));
  a.status.push_back(s);
  timings_pub_.publish(a);
  if (f.total_ms <= 0.0) return;  // no frame was processed
  for (const auto& [stage, ms] : {std::pair<const char*, double>{"filter", f.times.filter_ms}, {"planes", f.times.planes_ms},
                                  {"clusters", f.times.clusters_ms}, {"describe", f.describe_ms}, {"match", f.match_ms}, {"frame", f.total_ms}})
    stage_timings_.add(stage, ms);
}

bool RecogniserNode::onList(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::string out;
  char line[200];
  for (size_t k = 0; k < last_.detections.size(); ++k) {
    const auto& d = last_.detections[k];
    const int n = std::snprintf(line, sizeof line, "%s%zu: %zu points at (%.2f, %.2f, %.2f) m, ", static_cast<int>(k) == selected_ ? "* " : "  ",
                                k, d.points.size(), d.centroid.x(), d.centroid.y(), d.centroid.z());
    if (d.match.object.empty())
      std::snprintf(line + n, sizeof line - n, library_->views().empty() ? "unknown (nothing recorded)\n" : "unknown (no recorded view of its size)\n");
    else
      std::snprintf(line + n, sizeof line - n, "%s %s (chi2 %.3f, threshold %.3f)\n", d.match.known ? "is" : "unknown, nearest",
                    d.match.object.c_str(), d.match.distance, d.match.threshold);
    out += line;
  }
  res.success = !last_.detections.empty();
  res.message = res.success ? out : "no clusters in view (" + last_.status + ")";
  return true;
}

int RecogniserNode::nearestDetection(const Eigen::Vector3f& p, float within) const {
  int best = -1;
  for (size_t k = 0; k < last_.detections.size(); ++k)
    if ((last_.detections[k].centroid - p).norm() <= within &&
        (best < 0 || (last_.detections[k].centroid - p).norm() < (last_.detections[best].centroid - p).norm()))
      best = static_cast<int>(k);
  return best;
}

void RecogniserNode::onClicked(const geometry_msgs::PointStamped::ConstPtr& msg) {
  if (last_.detections.empty()) {
    ROS_WARN("recogniser: clicked point ignored: no clusters in view");
    return;
  }
  geometry_msgs::PoseStamped clicked;
  clicked.header.frame_id = msg->header.frame_id;  // stamp 0: the robot stands while it records, the latest will do
  clicked.pose.position = msg->point;
  clicked.pose.orientation.w = 1.0;
  std::string why;
  const auto in_camera = tf_.pose(clicked, last_camera_frame_, why);
  if (!in_camera) {
    ROS_WARN("recogniser: clicked point in %s not usable: %s", msg->header.frame_id.c_str(), why.c_str());
    return;
  }
  const auto& c = in_camera->pose.position;
  const Eigen::Vector3f p(c.x, c.y, c.z);
  const int k = nearestDetection(p, kClickReach);
  if (k < 0) {
    ROS_WARN("recogniser: no cluster within %.1f m of the clicked point", kClickReach);
    return;
  }
  selected_ = k, selected_at_ = last_.detections[k].centroid;
  ROS_INFO("recogniser: selected cluster %d of %zu (%zu points) at the clicked point", k, last_.detections.size(),
           last_.detections[k].points.size());
  publishMarkers(last_camera_frame_, ros::Time::now());
}

bool RecogniserNode::onSelect(int step, std_srvs::Trigger::Response& res) {
  const int n = static_cast<int>(last_.detections.size());
  res.success = n > 0;
  if (!res.success) return res.message = "no clusters in view", true;
  selected_ = ((selected_ + step) % n + n) % n;
  selected_at_ = last_.detections[selected_].centroid;
  res.message = "selected cluster " + std::to_string(selected_) + " of " + std::to_string(n);
  publishMarkers(last_camera_frame_, ros::Time::now());  // the cluster boxes are in the camera frame
  return true;
}

bool RecogniserNode::onRecord(ObjectName::Request& req, ObjectName::Response& res) {
  if (last_.detections.empty()) return res.success = false, res.message = "no clusters in view", true;
  std::string why;
  const auto& d = last_.detections[selected_];
  res.success = library_->add(req.name, d.vfh, d.extent.norm(), why);
  res.message = res.success ? "recorded a view of '" + req.name + "' (" + std::to_string(library_->views().size()) +
                                  " views, threshold " + std::to_string(library_->threshold()) + ")" : why;
  ROS_INFO("recogniser: record %s: %s", req.name.c_str(), res.message.c_str());
  return true;
}

bool RecogniserNode::onReload(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  library_ = std::make_unique<recognition::SignatureLibrary>(library_dir_);
  res.success = library_->problems().empty();
  res.message = std::to_string(library_->views().size()) + " views of " + std::to_string(library_->objects().size()) +
                " objects" + (res.success ? "" : ", " + std::to_string(library_->problems().size()) + " files skipped");
  return true;
}

bool RecogniserNode::onDelete(ObjectName::Request& req, ObjectName::Response& res) {
  std::string why;
  res.success = library_->remove(req.name, why);
  res.message = res.success ? "deleted '" + req.name + "'" : why;
  return true;
}

}  // namespace fleet_mapping
