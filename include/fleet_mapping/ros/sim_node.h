#pragma once
// ROS face of the simulator: one node for the whole world, publishing /clock and, per robot namespace,
// the depth cloud, odometry, odom -> base_link TF and ground truth; listening to track speed commands.
#include <ros/ros.h>
#include <std_msgs/Float32.h>
#include <geometry_msgs/Twist.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>
#include <string>
#include <vector>

#include "fleet_mapping/ros/sim_cameras.h"
#include "fleet_mapping/sim/simulation.h"

namespace fleet_mapping {

class SimNode {
 public:
  SimNode(ros::NodeHandle nh, ros::NodeHandle pnh);  // throws on a bad world file or settings
  void run();                                        // steps and publishes until shutdown

 private:
  struct RobotIo {
    std::string prefix;  // TF prefix, "robot1/"
    ros::Publisher cloud, depth, info, odom, truth, collisions;
    long collisions_sent = -1;  // the count last published on ground_truth/collisions
    std::vector<ros::Subscriber> subs;
    double left = 0.0, right = 0.0;
  };

  void addRobot(const std::string& name);
  void publishOdometry(size_t i, const ros::Time& stamp);
  void publishCamera(size_t i, const ros::Time& stamp);
  void onTrack(size_t i, bool left, const std_msgs::Float32::ConstPtr& msg);
  void onTwist(size_t i, const geometry_msgs::Twist::ConstPtr& msg);
  void publishWorldTf();
  ros::Time stamp() const;

  ros::NodeHandle nh_, pnh_;
  std::unique_ptr<sim::Simulation> sim_;
  std::unique_ptr<SimCameras> cameras_;  // the world's infrastructure cameras and move_object
  std::vector<RobotIo> io_;
  ros::Publisher clock_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  double real_time_factor_ = 1.0, odom_rate_hz_ = 50.0, clock_start_ = 1.0;
  bool publish_depth_image_ = false;
  std::string motor_topic_ = "robot/motor";  // <robot>/<motor_topic>/{left,right}/speed drive the tracks
                                             // (hardware/motor when the firmware in simavr drives them)
  std::vector<std::string> firmware_robots_;  // their tracks follow <robot>/hardware/motor only (the firmware in
                                              // simavr drives them), whatever motor_topic says
  bool cmd_vel_ = true;  // <robot>/cmd_vel drives them too (off when the firmware drives: no way round its fail-safes)
  bool wheel_odometry_ = true;     // false: no <robot>/odom nor odom -> base_link (the robots have no encoders)
  bool publish_world_tf_ = false;  // world -> <robot>/odom from ground truth (no mapper running)
  bool world_tf_from_truth_ = false;  // that transform follows the truth at the odometry rate (a perfect
                                      // localiser on a building map) instead of staying the spawn pose
  std::string world_frame_ = "world";
};

}  // namespace fleet_mapping
