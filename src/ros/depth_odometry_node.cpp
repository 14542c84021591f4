#include "fleet_mapping/ros/depth_odometry_node.h"

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/common/stopwatch.h"
#include "fleet_mapping/mapping/mapper_params.h"
#include "fleet_mapping/ros/conversions.h"
#include "fleet_mapping/ros/params.h"

namespace fleet_mapping {

DepthOdometryNode::DepthOdometryNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  const ros_conv::RosParamSource params(pnh_);
  const auto model = ros_conv::robotModelOf(nh_);
  if (!model) throw SettingsError(nh_.resolveName("robot_description") + ": not set (load the robot's URDF)");
  mapping::DepthOdometrySettings s;
  s.motion.track_width = model->track_width;
  s.map.robot_height = model->height;
  s = mapping::readDepthOdometrySettings(params, s);
  odometry_ = std::make_unique<mapping::DepthOdometry>(s, model->base_T_camera);
  double command_timeout = 0.5;
  params.read("command_timeout", command_timeout);
  require(command_timeout > 0.0, "~command_timeout", "must be > 0 s");
  commands_ = std::make_unique<mapping::CommandedMotion>(s.motion, command_timeout);
  const std::string prefix = ros_conv::tfPrefixForNamespace(nh_.getNamespace());
  odom_frame_ = prefix + "odom", base_frame_ = prefix + "base_link", camera_frame_ = prefix + "camera_depth_optical_frame";
  params.read("odom_frame", odom_frame_);
  params.read("base_frame", base_frame_);
  params.read("camera_frame", camera_frame_);
  std::string motor_topic = "robot/motor";
  params.read("motor_topic", motor_topic);
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 20);
  // Queue of one: a frame that arrives while the last is still being matched replaces it (never a backlog).
  cloud_sub_ = nh_.subscribe("camera/depth/points", 1, &DepthOdometryNode::onCloud, this);
  left_sub_ = nh_.subscribe<std_msgs::Float32>(motor_topic + "/left/speed", 10, [this](const auto& m) { onTrack(true, m->data); });
  right_sub_ = nh_.subscribe<std_msgs::Float32>(motor_topic + "/right/speed", 10, [this](const auto& m) { onTrack(false, m->data); });
  diagnostics_.setHardwareID(prefix + "depth_odometry");
  diagnostics_.add("depth odometry", this, &DepthOdometryNode::report);
  ROS_INFO("depth_odometry: %s -> %s from %s and %s/{left,right}/speed (track width %.3f m)", odom_frame_.c_str(),
           base_frame_.c_str(), cloud_sub_.getTopic().c_str(), motor_topic.c_str(), model->track_width);
}

void DepthOdometryNode::onTrack(bool left, float speed) {
  if (!std::isfinite(speed)) {
    ROS_WARN_THROTTLE(5.0, "depth_odometry: ignoring a non-finite track speed");
    return;
  }
  (left ? left_ : right_) = speed;
  commands_->command(ros::Time::now().toSec(), left_, right_);
}

void DepthOdometryNode::onCloud(const sensor_msgs::PointCloud2::ConstPtr& msg) {
  PointView view;
  std::string why;
  if (!ros_conv::pointViewOf(*msg, view, why)) {
    ++counts_["skipped: malformed"];
    ROS_WARN_THROTTLE(5.0, "depth_odometry: skipping cloud: %s", why.c_str());
    return;
  }
  if (msg->header.frame_id != camera_frame_)
    ROS_WARN_ONCE("depth_odometry: clouds in '%s', the URDF's camera is '%s': using the URDF's pose", msg->header.frame_id.c_str(), camera_frame_.c_str());
  const double t = msg->header.stamp.toSec();
  const auto t0 = SteadyClock::now();
  const mapping::OdometryEstimate e = odometry_->update(view, t, commands_->takeUntil(t));
  ms_last_ = msSince(t0);
  timings_.add("update", ms_last_);
  if (!e.ok) {
    ++counts_["skipped: " + e.why];
    ROS_WARN_THROTTLE(5.0, "depth_odometry: frame refused: %s", e.why.c_str());
    return;
  }
  if (e.state == mapping::OdometryState::kLost && last_.state != mapping::OdometryState::kLost)
    ROS_WARN("depth_odometry: lost (%s): coasting on the track commands, searching its local map wide", e.why.c_str());
  if (e.state != mapping::OdometryState::kLost && last_.state == mapping::OdometryState::kLost)
    ROS_INFO("depth_odometry: tracking again after %zu lost frames", odometry_->framesLost());
  ++counts_[mapping::toString(e.state)];
  last_ = e;
  publish(e, msg->header.stamp);
  diagnostics_.update();
}

void DepthOdometryNode::publish(const mapping::OdometryEstimate& e, const ros::Time& stamp) {
  nav_msgs::Odometry odom;
  odom.header.stamp = stamp;
  odom.header.frame_id = odom_frame_;
  odom.child_frame_id = base_frame_;
  odom.pose.pose = ros_conv::toPose(e.pose);
  const int at[3] = {0, 1, 5};  // x, y, yaw in the 6x6 (x y z roll pitch yaw) row-major covariance
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) odom.pose.covariance[at[r] * 6 + at[c]] = e.covariance(r, c);
  for (int d : {2, 3, 4}) odom.pose.covariance[d * 7] = 1e-6;  // a planar base on the floor
  odom.twist.twist.linear.x = e.v;
  odom.twist.twist.angular.z = e.w;
  for (int d : {0, 7, 14, 21, 28, 35}) odom.twist.covariance[d] = 1e-2;
  odom_pub_.publish(odom);
  tf_.sendTransform(ros_conv::toTransform(e.pose, odom_frame_, base_frame_, stamp));
}

void DepthOdometryNode::report(diagnostic_updater::DiagnosticStatusWrapper& s) {
  using diagnostic_msgs::DiagnosticStatus;
  const bool lost = last_.state == mapping::OdometryState::kLost;
  s.summary(lost ? DiagnosticStatus::WARN : DiagnosticStatus::OK, mapping::toString(last_.state));
  for (const auto& kv : counts_) s.add(kv.first, kv.second);
  s.add("local maps started", odometry_->localMapsStarted());
  s.add("last frame ms", ms_last_);
  s.add("last match", last_.match.ok ? "ok" : last_.why);
}

}  // namespace fleet_mapping
