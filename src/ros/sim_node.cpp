#include "fleet_mapping/ros/sim_node.h"

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/UInt32.h>

#include <algorithm>
#include <cmath>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/ros/conversions.h"
#include "fleet_mapping/ros/params.h"
#include "fleet_mapping/sim/sim_params.h"
#include "fleet_mapping/sim/world_loader.h"

namespace fleet_mapping {

SimNode::SimNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  const ros_conv::RosParamSource params(pnh_);
  std::string world_path;
  if (!params.get("world", world_path)) throw SettingsError("~world: required (path to a world YAML file)");
  sim::World world = sim::loadWorldFile(world_path);
  params.read("real_time_factor", real_time_factor_);
  params.read("odom_rate_hz", odom_rate_hz_);
  params.read("clock_start", clock_start_);
  params.read("publish_depth_image", publish_depth_image_);
  params.read("motor_topic", motor_topic_);
  params.read("cmd_vel", cmd_vel_);
  params.read("firmware_robots", firmware_robots_);
  params.read("world_frame", world_frame_);
  params.read("publish_world_tf", publish_world_tf_);
  params.read("world_tf_from_truth", world_tf_from_truth_);
  params.read("wheel_odometry", wheel_odometry_);
  require(real_time_factor_ >= 0.0, "~real_time_factor", "must be >= 0 (0 = as fast as possible)");
  require(odom_rate_hz_ > 0.0, "~odom_rate_hz", "must be > 0");
  std::vector<std::string> names;
  for (const auto& r : world.robots) names.push_back(r.name);
  params.read("robots", names);
  sim_ = std::make_unique<sim::Simulation>(std::move(world), sim::readSimSettings(params));
  clock_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  for (const auto& n : names) addRobot(n);
  if (publish_world_tf_ && !world_tf_from_truth_) publishWorldTf();
  cameras_ = std::make_unique<SimCameras>(nh_, pnh_, *sim_, world_frame_, static_tf_);
  ROS_INFO("sim: world '%s', %zu robot(s), camera %dx%d at %.1f Hz, real-time factor %.2f",
           sim_->world().name.c_str(), io_.size(), sim_->camera().intrinsics().width,
           sim_->camera().intrinsics().height, sim_->camera().settings().rate_hz, real_time_factor_);
}

// Each robot's body comes from /<name>/robot_description (its links already carry the TF prefix).
void SimNode::addRobot(const std::string& name) {
  const sim::RobotSpawn* spawn = sim_->world().findRobot(name);
  if (!spawn) throw SettingsError("~robots: '" + name + "' has no entry in the world file's robots list");
  ros::NodeHandle rn(nh_, name);
  const auto model = ros_conv::robotModelOf(rn);
  if (!model) throw SettingsError(rn.resolveName("robot_description") + ": not set (load the robot's URDF)");
  const size_t i = sim_->addRobot(name, *model, spawn->pose);
  RobotIo io;
  io.prefix = ros_conv::tfPrefixForNamespace(rn.getNamespace());
  io.cloud = rn.advertise<sensor_msgs::PointCloud2>("camera/depth/points", 2);
  io.odom = rn.advertise<nav_msgs::Odometry>("odom", 20);
  io.truth = rn.advertise<geometry_msgs::PoseStamped>("ground_truth/pose", 20);
  if (publish_depth_image_) {
    io.depth = rn.advertise<sensor_msgs::Image>("camera/depth/image_raw", 2);
    io.info = rn.advertise<sensor_msgs::CameraInfo>("camera/depth/camera_info", 2);
  }
  io.collisions = rn.advertise<std_msgs::UInt32>("ground_truth/collisions", 1, true);
  const bool firmware = std::find(firmware_robots_.begin(), firmware_robots_.end(), name) != firmware_robots_.end();
  const std::string motor = firmware ? "hardware/motor" : motor_topic_;
  io.subs.push_back(rn.subscribe<std_msgs::Float32>(motor + "/left/speed", 10,
                                                    [this, i](const auto& m) { onTrack(i, true, m); }));
  io.subs.push_back(rn.subscribe<std_msgs::Float32>(motor + "/right/speed", 10,
                                                    [this, i](const auto& m) { onTrack(i, false, m); }));
  if (cmd_vel_ && !firmware) io.subs.push_back(rn.subscribe<geometry_msgs::Twist>("cmd_vel", 10, [this, i](const auto& m) { onTwist(i, m); }));
  else ROS_INFO("sim: %s's tracks follow %s only (cmd_vel not subscribed)", name.c_str(), (rn.resolveName(motor) + "/*/speed").c_str());
  io_.push_back(std::move(io));
}

void SimNode::onTrack(size_t i, bool left, const std_msgs::Float32::ConstPtr& msg) {
  if (!std::isfinite(msg->data)) {
    ROS_WARN_THROTTLE(1.0, "sim: ignoring non-finite track speed for %s", sim_->robot(i).name.c_str());
    return;
  }
  (left ? io_[i].left : io_[i].right) = msg->data;
  sim_->commandTracks(i, io_[i].left, io_[i].right);
}

void SimNode::onTwist(size_t i, const geometry_msgs::Twist::ConstPtr& msg) {
  if (!std::isfinite(msg->linear.x) || !std::isfinite(msg->angular.z)) {
    ROS_WARN_THROTTLE(1.0, "sim: ignoring non-finite cmd_vel for %s", sim_->robot(i).name.c_str());
    return;
  }
  sim_->commandTwist(i, msg->linear.x, msg->angular.z);
}

// Odometry starts at the origin where the robot spawned, so world -> odom is the (fixed) spawn pose.
void SimNode::publishWorldTf() {
  std::vector<geometry_msgs::TransformStamped> all;
  for (size_t i = 0; i < io_.size(); ++i)
    all.push_back(ros_conv::toTransform(sim_->robot(i).base.pose(), world_frame_, io_[i].prefix + "odom", stamp()));
  static_tf_.sendTransform(all);
}

ros::Time SimNode::stamp() const { return ros::Time(clock_start_ + sim_->time()); }

void SimNode::publishOdometry(size_t i, const ros::Time& stamp) {
  const sim::SimRobot& r = sim_->robot(i);
  RobotIo& io = io_[i];
  nav_msgs::Odometry odom;
  odom.header.stamp = stamp;
  odom.header.frame_id = io.prefix + "odom";
  odom.child_frame_id = io.prefix + "base_link";
  odom.pose.pose = ros_conv::toPose(r.odometry.pose());
  odom.twist.twist.linear.x = r.base.linearVelocity();
  odom.twist.twist.angular.z = r.base.angularVelocity();
  for (int d : {0, 7, 14, 21, 28, 35}) odom.pose.covariance[d] = odom.twist.covariance[d] = 1e-3;
  if (wheel_odometry_) {  // else a robot without encoders: depth_odometry_node publishes odom
    io.odom.publish(odom);
    tf_.sendTransform(ros_conv::toTransform(r.odometry.pose(), odom.header.frame_id, odom.child_frame_id, stamp));
  }
  if (wheel_odometry_ && publish_world_tf_ && world_tf_from_truth_)  // a perfect localiser: world -> base_link is the truth
    tf_.sendTransform(ros_conv::toTransform(compose(r.base.pose(), inverse(r.odometry.pose())), world_frame_,
                                            odom.header.frame_id, stamp));
  geometry_msgs::PoseStamped truth;
  truth.header.stamp = stamp;
  truth.header.frame_id = world_frame_;
  truth.pose = ros_conv::toPose(r.base.pose());
  io.truth.publish(truth);
  if (static_cast<long>(r.collisions) == io.collisions_sent) return;
  std_msgs::UInt32 c;  // steps refused because the footprint would touch something (latched, sent when it changes)
  c.data = r.collisions;
  io.collisions.publish(c);
  io.collisions_sent = r.collisions;
}

void SimNode::publishCamera(size_t i, const ros::Time& stamp) {
  const DepthImage img = sim_->renderCamera(i);
  const std::string frame = io_[i].prefix + "camera_depth_optical_frame";
  const auto& k = sim_->camera().intrinsics();
  io_[i].cloud.publish(ros_conv::toPointCloud2(img, k, frame, stamp));
  if (!publish_depth_image_) return;
  io_[i].depth.publish(ros_conv::toDepthImageMsg(img, frame, stamp));
  io_[i].info.publish(ros_conv::toCameraInfo(k, frame, stamp));
}

void SimNode::run() {
  const double camera_period = 1.0 / sim_->camera().settings().rate_hz, odom_period = 1.0 / odom_rate_hz_;
  double next_camera = 0.0, next_odom = 0.0;
  ros::WallTime wall0 = ros::WallTime::now();
  double sim0 = sim_->time();
  while (ros::ok()) {
    sim_->step();
    const ros::Time now = stamp();
    rosgraph_msgs::Clock clock;
    clock.clock = now;
    clock_.publish(clock);
    const bool odom_due = sim_->time() + 1e-9 >= next_odom, camera_due = sim_->time() + 1e-9 >= next_camera;
    for (size_t i = 0; i < io_.size(); ++i) {
      if (odom_due) publishOdometry(i, now);
      if (camera_due) publishCamera(i, now);
    }
    if (odom_due) next_odom += odom_period;
    if (camera_due) next_camera += camera_period;
    cameras_->publishIfDue(now);
    ros::spinOnce();
    if (real_time_factor_ <= 0.0) continue;
    const ros::WallTime due = wall0 + ros::WallDuration((sim_->time() - sim0) / real_time_factor_);
    const ros::WallTime wall = ros::WallTime::now();
    if (due > wall) {
      (due - wall).sleep();
    } else if ((wall - due).toSec() > 0.5) {  // cannot keep up: run slower rather than burst
      ROS_WARN_THROTTLE(10.0, "sim: running slower than real-time factor %.2f", real_time_factor_);
      wall0 = wall;
      sim0 = sim_->time();
    }
  }
}

}  // namespace fleet_mapping
