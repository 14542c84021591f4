// Drives a robot along a scripted route of track speeds (with ~record_at set, asking the recogniser to record
// the object in view then, as a user would during a stop), then (with ~goal set) sends it to that goal through
// the planner and mission nodes and waits for it to arrive; logs ground truth against odometry, writes the
// run (trajectory.csv, drive_summary.txt, goal_summary.txt, topdown.png; with a record, record.txt and
// objects_seen.csv: what the recogniser placed, when) to ~results_dir, then exits.
#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/Float32.h>
#include <ros/topic.h>
#include <std_msgs/String.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "fleet_mapping/MapObject.h"
#include "fleet_mapping/ObjectName.h"
#include "fleet_mapping/SaveMap.h"

#include "fleet_mapping/common/depth_colormap.h"
#include "fleet_mapping/ros/conversions.h"
#include "fleet_mapping/ros/params.h"
#include "fleet_mapping/sim/sim_params.h"
#include "fleet_mapping/sim/trajectory_log.h"
#include "fleet_mapping/sim/world_loader.h"
#include "fleet_mapping/sim/world_raster.h"

namespace fm = fleet_mapping;

namespace {

// Ground truth for the picture: everything the robot's body could touch, floor to its height (URDF).
void writeResults(const std::string& dir, const std::string& world_path, double robot_height,
                  const fm::sim::TrajectoryLog& log) {
  log.writeCsv(dir + "/trajectory.csv");
  std::ofstream(dir + "/drive_summary.txt") << log.summary();
  if (world_path.empty()) return;
  const auto raster = fm::sim::rasterizeWorld(fm::sim::loadWorldFile(world_path), 0.02, 0.02, robot_height);
  cv::Mat picture = fm::sim::drawRaster(raster);
  fm::sim::drawTrajectory(picture, raster, log.truth(), cv::Scalar(0, 160, 0));        // truth: green
  fm::sim::drawTrajectory(picture, raster, log.odomInWorld(), cv::Scalar(0, 0, 220));  // odometry: red
  fm::writeImageAtomically(dir + "/topdown.png", picture);
}

// Sends the goal (map frame) and spins until the mission reports it reached or gave up, or timeout (sim s).
std::string driveToGoal(ros::NodeHandle& nh, const std::string& frame, const std::vector<double>& goal, double timeout) {
  std::string status;
  ros::Subscriber sub = nh.subscribe<std_msgs::String>("mission_status", 10, [&](const std_msgs::String::ConstPtr& m) {
    status = m->data;
  });
  ros::Publisher pub = nh.advertise<geometry_msgs::PoseStamped>("goal_pose", 1, true);
  geometry_msgs::PoseStamped g;
  g.header.frame_id = frame;
  g.header.stamp = ros::Time::now();
  g.pose.position.x = goal[0], g.pose.position.y = goal[1], g.pose.orientation.w = 1.0;
  pub.publish(g);
  ROS_INFO("scripted_drive: sent the goal (%.2f, %.2f) in %s", goal[0], goal[1], frame.c_str());
  const ros::Time end = ros::Time::now() + ros::Duration(timeout);
  for (ros::Rate r(20.0); ros::ok() && ros::Time::now() < end; r.sleep()) {
    ros::spinOnce();
    if (status == "at the goal" || status.rfind("stuck", 0) == 0) return status;
  }
  return "timed out (" + status + ")";
}

// Asks a save_map service (fleet_mapping/SaveMap) to write path; an error is logged, the drive goes on.
void saveVia(const std::string& service, const std::string& path) {
  fleet_mapping::SaveMap save;
  save.request.path = path;
  if (!ros::service::waitForService(service, ros::Duration(5.0)) || !ros::service::call(service, save) ||
      !save.response.success)
    ROS_ERROR("scripted_drive: could not save %s via %s: %s", path.c_str(), service.c_str(), save.response.message.c_str());
}

// The merger's map (merged_map.{pgm,yaml}, merged_map_overlay.png) and its status (merge_status.txt).
void saveMerged(const std::string& service, const std::string& dir) {
  saveVia(service, dir + "/merged_map");
  const auto status = ros::topic::waitForMessage<std_msgs::String>("/map_merge/status", ros::Duration(3.0));
  std::ofstream(dir + "/merge_status.txt") << (status ? status->data : std::string("no status from the merger\n"));
}

// The demo's user at the recogniser: clicks the object (a point on /clicked_point, as rviz's Publish Point
// tool does) when ~record_point is set, then asks the record service to record the selected cluster as name.
// Returns the answer, for the log.
std::string recordVia(ros::NodeHandle& pnh, const std::string& service, const std::string& name) {
  std::vector<double> at;
  if (pnh.getParam("record_point", at) && at.size() == 3) {
    static ros::Publisher click = ros::NodeHandle().advertise<geometry_msgs::PointStamped>("/clicked_point", 1, true);
    geometry_msgs::PointStamped p;
    p.header.frame_id = pnh.param<std::string>("record_point_frame", "map"), p.header.stamp = ros::Time::now();
    p.point.x = at[0], p.point.y = at[1], p.point.z = at[2];
    click.publish(p);
    ros::WallDuration(0.5).sleep();  // the recogniser's subscription connects and selects
  }
  fleet_mapping::ObjectName record;
  record.request.name = name;
  if (!ros::service::waitForService(service, ros::Duration(2.0))) return "no " + service;
  if (!ros::service::call(service, record)) return service + " failed";
  return (record.response.success ? "" : "refused: ") + record.response.message;
}

std::string goalSummary(const std::vector<double>& goal, const std::string& status, const fm::Pose2D& truth) {
  std::ostringstream ss;
  ss << "goal: " << goal[0] << " " << goal[1] << " m (map frame = world frame here)\n"
     << "mission_status: " << status << "\n"
     << "final_truth_error: " << std::hypot(truth.x - goal[0], truth.y - goal[1]) << " m\n";
  return ss.str();
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "scripted_drive");
  ros::NodeHandle nh, pnh("~");
  fm::sim::Route route;
  try {
    route = fm::sim::readRoute(fm::ros_conv::RosParamSource(pnh));
  } catch (const std::exception& e) {
    ROS_FATAL("scripted_drive: %s", e.what());
    return 1;
  }
  const double start_delay = pnh.param("start_delay", 1.0), rate = pnh.param("rate_hz", 20.0);
  const std::string results_dir = pnh.param<std::string>("results_dir", ""), world = pnh.param<std::string>("world", "");
  ros::Publisher left = nh.advertise<std_msgs::Float32>("robot/motor/left/speed", 5);
  ros::Publisher right = nh.advertise<std_msgs::Float32>("robot/motor/right/speed", 5);
  fm::sim::TrajectoryLog log;
  nav_msgs::Odometry::ConstPtr odom;
  auto onOdom = [&](const nav_msgs::Odometry::ConstPtr& m) { odom = m; };
  auto onTruth = [&](const geometry_msgs::PoseStamped::ConstPtr& m) {
    if (odom) log.add({m->header.stamp.toSec(), fm::ros_conv::toPose2D(m->pose), fm::ros_conv::toPose2D(odom->pose.pose)});
  };
  std::ostringstream seen;  // every object the recogniser placed: sim time, name, map position, belief
  seen << "t,name,x,y,belief\n";
  ros::Subscriber s3 = nh.subscribe<fm::MapObject>("objects_in", 50, [&](const fm::MapObject::ConstPtr& o) {
    seen << o->pose.header.stamp.toSec() << "," << o->name << "," << o->pose.pose.position.x << ","
         << o->pose.pose.position.y << "," << o->belief << "\n";
  });
  ros::Subscriber s1 = nh.subscribe<nav_msgs::Odometry>("odom", 20, onOdom);
  ros::Subscriber s2 = nh.subscribe<geometry_msgs::PoseStamped>("ground_truth/pose", 20, onTruth);
  while (ros::ok() && (ros::Time::now().isZero() || log.empty())) {  // wait for the clock and the robot
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
  const ros::Time start = ros::Time::now() + ros::Duration(start_delay);
  ROS_INFO("scripted_drive: %zu segments, %.1f s", route.segments().size(), route.duration());
  const double record_at = pnh.param("record_at", -1.0);  // s into the route; < 0: nothing to record
  std::string recorded;
  for (ros::Rate r(rate); ros::ok(); r.sleep()) {
    ros::spinOnce();
    if (record_at >= 0.0 && recorded.empty() && (ros::Time::now() - start).toSec() >= record_at) {
      recorded = recordVia(pnh, pnh.param<std::string>("record_service", "recogniser/record"), pnh.param<std::string>("record_name", "object"));
      ROS_INFO("scripted_drive: record: %s", recorded.c_str());
    }
    std_msgs::Float32 l, rr;
    double lv, rv;
    const bool going = route.commandAt((ros::Time::now() - start).toSec(), lv, rv);
    l.data = static_cast<float>(lv);
    rr.data = static_cast<float>(rv);
    left.publish(l);
    right.publish(rr);
    if (!going) break;
  }
  ros::Duration(0.5).sleep();  // let the robot come to rest, and the last poses arrive
  ros::spinOnce();
  ROS_INFO_STREAM("scripted_drive: route done\n" << log.summary());
  std::vector<double> goal;
  std::string goal_text;
  if (pnh.getParam("goal", goal) && goal.size() == 2) {
    const std::string status = driveToGoal(nh, pnh.param<std::string>("goal_frame", "map"), goal,
                                           pnh.param("goal_timeout", 120.0));
    ros::Duration(0.5).sleep();
    ros::spinOnce();
    goal_text = goalSummary(goal, status, log.empty() ? fm::Pose2D{} : log.truth().back());
    ROS_INFO_STREAM("scripted_drive: goal run done\n" << goal_text);
  }
  if (results_dir.empty()) return 0;
  if (!goal_text.empty()) std::ofstream(results_dir + "/goal_summary.txt") << goal_text;
  if (!recorded.empty()) std::ofstream(results_dir + "/record.txt") << "record: " << recorded << "\n";
  if (!recorded.empty()) std::ofstream(results_dir + "/objects_seen.csv") << seen.str();
  std::vector<std::string> more;  // other robots' maps: [service, file name, ...]
  pnh.getParam("save_more_maps", more);
  for (size_t k = 0; k + 1 < more.size(); k += 2) saveVia(more[k], results_dir + "/" + more[k + 1]);
  const std::string merged_service = pnh.param<std::string>("save_merged_map_service", "");
  if (!merged_service.empty()) saveMerged(merged_service, results_dir);
  const std::string save_service = pnh.param<std::string>("save_map_service", "");
  if (!save_service.empty()) saveVia(save_service, results_dir + "/map");  // the mapper's map of this drive
  try {
    const auto model = fm::ros_conv::robotModelOf(nh);
    const double height = model ? model->height : 0.5;
    writeResults(results_dir, world, height, log);
  } catch (const std::exception& e) {
    ROS_ERROR("scripted_drive: cannot write results: %s", e.what());
    return 1;
  }
  return 0;
}
