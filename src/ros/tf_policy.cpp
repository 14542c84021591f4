// The one TF and time rule of every node (see tf_policy.h).
#include "fleet_mapping/ros/tf_policy.h"

#include <tf2_eigen/tf2_eigen.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

#include <cmath>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/ros/params.h"

namespace fleet_mapping {
namespace ros_conv {

TfPolicySettings readTfPolicy(const ParamSource& p, TfPolicySettings s) {
  p.read("tf_timeout", s.timeout);
  p.read("tf_max_age", s.max_age);
  p.read("tf_future_tolerance", s.future_tolerance);
  p.read("tf_fallback_latest", s.fallback_latest);
  require(std::isfinite(s.timeout) && s.timeout >= 0.0 && s.timeout <= 5.0, "~tf_timeout", "must be in [0, 5] s");
  require(std::isfinite(s.max_age) && s.max_age > 0.0, "~tf_max_age", "must be > 0 s");
  require(std::isfinite(s.future_tolerance) && s.future_tolerance >= 0.0, "~tf_future_tolerance", "must be >= 0 s");
  return s;
}

std::string tf2FrameName(const std::string& frame) {
  return !frame.empty() && frame[0] == '/' ? frame.substr(1) : frame;
}

std::optional<Eigen::Isometry3d> TfPolicy::atStamp(const std::string& target, const std::string& source,
                                                   const ros::Time& stamp, std::string& why) {
  const ros::Time now = ros::Time::now();
  if (stamp > now + ros::Duration(s_.future_tolerance)) {
    why = "stamped " + std::to_string((stamp - now).toSec()) + " s in the future";
    return drop(&TfCounts::future, why);
  }
  if ((now - stamp).toSec() > s_.max_age) {
    why = stamp.isZero() ? "unstamped (stamp 0)" : std::to_string((now - stamp).toSec()) + " s old";
    return drop(&TfCounts::too_old, why);
  }
  std::string ignored;
  if (auto t = lookup(target, source, stamp, s_.timeout, why)) return count(&TfCounts::placed, t);
  if (s_.fallback_latest)
    if (auto t = lookup(target, source, ros::Time(0), 0.0, ignored)) return count(&TfCounts::latest_used, t);
  return drop(&TfCounts::no_transform, why);
}

std::optional<Eigen::Isometry3d> TfPolicy::latest(const std::string& target, const std::string& source,
                                                  std::string& why, ros::Time* stamp) {
  const std::string t_name = tf2FrameName(target), s_name = tf2FrameName(source);
  try {
    const auto t = buffer_.lookupTransform(t_name, s_name, ros::Time(0), ros::Duration(s_.timeout));
    const double age = (ros::Time::now() - t.header.stamp).toSec();
    if (!t.header.stamp.isZero() && age > s_.max_age) {  // stamp 0: static transforms only, always current
      why = "the latest " + t_name + " -> " + s_name + " is " + std::to_string(age) + " s old";
      return drop(&TfCounts::too_old, why);
    }
    if (stamp) *stamp = t.header.stamp;
    return count(&TfCounts::placed, std::optional<Eigen::Isometry3d>(tf2::transformToEigen(t)));
  } catch (const tf2::TransformException& e) {
    why = e.what();
    return drop(&TfCounts::no_transform, why);
  }
}

std::optional<geometry_msgs::PoseStamped> TfPolicy::pose(const geometry_msgs::PoseStamped& in,
                                                         const std::string& target, std::string& why) {
  try {
    geometry_msgs::PoseStamped out;
    buffer_.transform(in, out, tf2FrameName(target), ros::Duration(s_.timeout));
    return count(&TfCounts::placed, std::optional<geometry_msgs::PoseStamped>(out));
  } catch (const tf2::TransformException& e) {
    why = e.what();
    return drop(&TfCounts::no_transform, why);
  }
}

std::optional<Eigen::Isometry3d> TfPolicy::lookup(const std::string& target, const std::string& source,
                                                  const ros::Time& stamp, double timeout, std::string& why) {
  try {
    return tf2::transformToEigen(
        buffer_.lookupTransform(tf2FrameName(target), tf2FrameName(source), stamp, ros::Duration(timeout)));
  } catch (const tf2::TransformException& e) {
    why = e.what();
    return std::nullopt;
  }
}

std::nullopt_t TfPolicy::drop(long TfCounts::*reason, const std::string& why) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++(counts_.*reason);
  last_drop_ = why;
  return std::nullopt;
}

TfCounts TfPolicy::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

void TfPolicy::report(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  std::lock_guard<std::mutex> lock(mutex_);
  const long dropped = counts_.dropped() - reported_.dropped();
  const long placed = counts_.placed + counts_.latest_used - reported_.placed - reported_.latest_used;
  if (dropped == 0) stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "nothing dropped");
  else if (placed > 0) stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "some data dropped: " + last_drop_);
  else stat.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "all data dropped: " + last_drop_);
  stat.add("placed", counts_.placed);
  stat.add("placed with the latest transform", counts_.latest_used);
  stat.add("dropped: no transform", counts_.no_transform);
  stat.add("dropped: too old", counts_.too_old);
  stat.add("dropped: in the future", counts_.future);
  reported_ = counts_;
}

NodeDiagnostics::NodeDiagnostics(const std::string& hardware_id, TfPolicy& policy, ros::NodeHandle nh)
    : updater_(nh, ros::NodeHandle("~")) {
  updater_.setHardwareID(hardware_id);
  updater_.add("TF", [&policy](diagnostic_updater::DiagnosticStatusWrapper& s) { policy.report(s); });
  timer_ = nh.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) { updater_.update(); });
}

void NodeDiagnostics::add(const std::string& name,
                          std::function<void(diagnostic_updater::DiagnosticStatusWrapper&)> task) {
  updater_.add(name, std::move(task));
}

NodeTf::NodeTf(const std::string& node, ros::NodeHandle nh, ros::NodeHandle pnh, TfPolicySettings defaults)
    : TfPolicy(buffer, readTfPolicy(RosParamSource(pnh), defaults)), diagnostics_(node, *this, nh) {}

}  // namespace ros_conv
}  // namespace fleet_mapping
