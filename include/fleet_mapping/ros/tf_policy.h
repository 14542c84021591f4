#pragma once
// One TF and time rule for every node. Data (a cloud, detections) is placed at its own stamp, waiting at most
// tf_timeout for the transform, and dropped when older than tf_max_age or stamped in the future; a robot's pose
// "now" is the latest transform, refused when older than tf_max_age. Every refusal is counted by reason and
// reported once a second on /diagnostics ("<node's full name>: TF", e.g. "robot1/mapper: TF").
#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Geometry>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "fleet_mapping/common/param_source.h"

namespace fleet_mapping {
namespace ros_conv {

struct TfPolicySettings {
  double timeout = 0.1;            // s to wait for a transform at a stamp
  double max_age = 1.0;            // s: older data, or an older latest pose, is dropped
  double future_tolerance = 0.05;  // s: data stamped later than now by more is dropped
  bool fallback_latest = false;    // no transform at the stamp: the latest one (bags with odd stamps)
};

// ~tf_timeout, ~tf_max_age, ~tf_future_tolerance, ~tf_fallback_latest over the given defaults; throws SettingsError.
TfPolicySettings readTfPolicy(const ParamSource& p, TfPolicySettings defaults = {});

// What was placed and what was dropped, by reason, since the node started.
struct TfCounts {
  long placed = 0, latest_used = 0, no_transform = 0, too_old = 0, future = 0;
  long dropped() const { return no_transform + too_old + future; }
};

class TfPolicy {
 public:
  TfPolicy(tf2_ros::Buffer& buffer, TfPolicySettings s) : buffer_(buffer), s_(s) {}

  // target_T_source at the data's stamp; nullopt, counted and explained in `why`, when it cannot be placed.
  std::optional<Eigen::Isometry3d> atStamp(const std::string& target, const std::string& source,
                                           const ros::Time& stamp, std::string& why);
  // target_T_source now: the latest transform (its time in `stamp` if given), refused when older than max_age.
  std::optional<Eigen::Isometry3d> latest(const std::string& target, const std::string& source, std::string& why,
                                          ros::Time* stamp = nullptr);
  // A commanded pose (a goal) in `target`: at its stamp (0: the latest), with no age rule.
  std::optional<geometry_msgs::PoseStamped> pose(const geometry_msgs::PoseStamped& in, const std::string& target,
                                                 std::string& why);

  TfCounts counts() const;
  // The counts as a diagnostic: OK when nothing was dropped since the last report, WARN when some data was,
  // ERROR when everything asked for since then was dropped.
  void report(diagnostic_updater::DiagnosticStatusWrapper& stat);

 private:
  std::optional<Eigen::Isometry3d> lookup(const std::string& target, const std::string& source,
                                          const ros::Time& stamp, double timeout, std::string& why);
  std::nullopt_t drop(long TfCounts::*reason, const std::string& why);
  template <class T>
  std::optional<T> count(long TfCounts::*outcome, std::optional<T> placed) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++(counts_.*outcome);
    return placed;
  }

  tf2_ros::Buffer& buffer_;
  TfPolicySettings s_;
  mutable std::mutex mutex_;  // counts, between callbacks and the diagnostics timer
  TfCounts counts_, reported_;  // reported_: the counts at the last report
  std::string last_drop_;
};

// A node's health on /diagnostics once a second (its own updater and wall timer; statuses are named
// "<node's full name>: <task>"): its TF policy as "TF", and whatever else the node adds.
class NodeDiagnostics {
 public:
  NodeDiagnostics(const std::string& hardware_id, TfPolicy& policy, ros::NodeHandle nh);
  void add(const std::string& name, std::function<void(diagnostic_updater::DiagnosticStatusWrapper&)> task);

 private:
  diagnostic_updater::Updater updater_;
  ros::WallTimer timer_;
};

namespace detail {
struct TfBuffers {  // constructed before the policy that reads them
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener{buffer};
};
}  // namespace detail

// A node's TF in one member: its buffer and listener, the policy over them (settings from ~tf_* over the node's
// defaults) and its diagnostics.
class NodeTf : private detail::TfBuffers, public TfPolicy {
 public:
  NodeTf(const std::string& node, ros::NodeHandle nh, ros::NodeHandle pnh, TfPolicySettings defaults);
  NodeDiagnostics& diagnostics() { return diagnostics_; }

 private:
  NodeDiagnostics diagnostics_;
};

// "robot1/odom" for "/robot1/odom": tf2 takes frame names without tf1's leading '/'.
std::string tf2FrameName(const std::string& frame);

}  // namespace ros_conv
}  // namespace fleet_mapping
