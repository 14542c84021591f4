#pragma once
// All conversions between the ROS-free cores and ROS messages.
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <string>

#include "fleet_mapping/common/depth_image.h"
#include "fleet_mapping/common/pose2d.h"
#include "fleet_mapping/sim/depth_camera.h"

namespace fleet_mapping {
namespace ros_conv {

// Organised x/y/z float32 cloud in the optical frame; NaN points where the camera saw nothing.
sensor_msgs::PointCloud2 toPointCloud2(const DepthImage& image, const PinholeIntrinsics& k,
                                       const std::string& frame, const ros::Time& stamp);
// The z field of an organised cloud as a depth image; false (with why) when the cloud is not organised
// or has no float32 z field.
bool depthFromPointCloud2(const sensor_msgs::PointCloud2& cloud, DepthImage& out, std::string& why);
// 32FC1 depth image in metres (REP 118) and its CameraInfo.
sensor_msgs::Image toDepthImageMsg(const DepthImage& image, const std::string& frame, const ros::Time& stamp);
sensor_msgs::CameraInfo toCameraInfo(const PinholeIntrinsics& k, const std::string& frame,
                                     const ros::Time& stamp);

// A BGR picture (8UC3) as a bgr8 Image.
sensor_msgs::Image toBgrImageMsg(const cv::Mat& bgr, const std_msgs::Header& header);
std_msgs::Header header(const std::string& frame, const ros::Time& stamp);

geometry_msgs::Pose toPose(const Pose2D& p);
Pose2D toPose2D(const geometry_msgs::Pose& p);
geometry_msgs::TransformStamped toTransform(const Pose2D& p, const std::string& parent, const std::string& child,
                                            const ros::Time& stamp);

}  // namespace ros_conv
}  // namespace fleet_mapping
