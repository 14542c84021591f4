#pragma once
// All conversions between the ROS-free cores and ROS messages.
#include <geometry_msgs/Pose.h>
#include <nav_msgs/OccupancyGrid.h>
#include <geometry_msgs/TransformStamped.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <string>

#include "fleet_mapping/common/depth_image.h"
#include "fleet_mapping/common/occupancy_grid.h"
#include "fleet_mapping/common/point_view.h"
#include "fleet_mapping/common/pose2d.h"
#include "fleet_mapping/costmap/costmap.h"
#include "fleet_mapping/sim/depth_camera.h"

namespace fleet_mapping {
namespace ros_conv {

// Unorganised x/y/z float32 cloud of points (frame metres).
sensor_msgs::PointCloud2 toPointCloud2(const std::vector<Eigen::Vector3f>& points, const std::string& frame,
                                       const ros::Time& stamp);
// Organised x/y/z float32 cloud in the optical frame; NaN points where the camera saw nothing.
sensor_msgs::PointCloud2 toPointCloud2(const DepthImage& image, const PinholeIntrinsics& k,
                                       const std::string& frame, const ros::Time& stamp);
// The z field of an organised cloud as a depth image; false (with why) when the cloud is not organised
// or has no float32 z field.
bool depthFromPointCloud2(const sensor_msgs::PointCloud2& cloud, DepthImage& out, std::string& why);
// A view of a cloud's x/y/z (float32 fields, any layout) without copying; false (with why) when they are
// missing, of another type, or the data is shorter than width * height * point_step.
bool pointViewOf(const sensor_msgs::PointCloud2& cloud, PointView& view, std::string& why);

nav_msgs::OccupancyGrid toOccupancyGridMsg(const OccupancyGridData& grid, const std::string& frame,
                                           const ros::Time& stamp);
// False (with why) on zero resolution or data.size() != width * height.
bool fromOccupancyGridMsg(const nav_msgs::OccupancyGrid& msg, OccupancyGridData& grid, std::string& why);

// map_msgs/OccupancyGridUpdate <-> a patch (checked against the grid by whoever applies it).
map_msgs::OccupancyGridUpdate toOccupancyGridUpdateMsg(const costmap::GridPatch& p, const std::string& frame,
                                                       const ros::Time& stamp);
costmap::GridPatch fromOccupancyGridUpdateMsg(const map_msgs::OccupancyGridUpdate& msg);

// 32FC1 depth image in metres (REP 118) and its CameraInfo.
sensor_msgs::Image toDepthImageMsg(const DepthImage& image, const std::string& frame, const ros::Time& stamp);
sensor_msgs::CameraInfo toCameraInfo(const PinholeIntrinsics& k, const std::string& frame,
                                     const ros::Time& stamp);

// A BGR picture (8UC3) as a bgr8 Image.
sensor_msgs::Image toBgrImageMsg(const cv::Mat& bgr, const std_msgs::Header& header);
std_msgs::Header header(const std::string& frame, const ros::Time& stamp);

geometry_msgs::Pose toPose(const Pose2D& p);
geometry_msgs::Point toPoint(const Eigen::Vector2d& p, double z = 0.0);
Pose2D toPose2D(const geometry_msgs::Pose& p);
Pose2D toPose2D(const geometry_msgs::Transform& t);  // a TF lookup's planar part
geometry_msgs::TransformStamped toTransform(const Pose2D& p, const std::string& parent, const std::string& child,
                                            const ros::Time& stamp);

}  // namespace ros_conv
}  // namespace fleet_mapping
