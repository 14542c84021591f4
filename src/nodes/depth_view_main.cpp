// Shows what a depth camera saw: an organised cloud in, a colourised depth picture out (and on disk).
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>

#include "fleet_mapping/common/depth_colormap.h"
#include "fleet_mapping/ros/conversions.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "depth_view");
  ros::NodeHandle nh, pnh("~");
  const std::string save_path = pnh.param<std::string>("save_path", "");
  const double min_depth = pnh.param("min_depth", 0.4), max_depth = pnh.param("max_depth", 6.0);
  const double save_period = pnh.param("save_period", 1.0);
  ros::Publisher pub = nh.advertise<sensor_msgs::Image>("image", 2);
  ros::WallTime last_save;
  unsigned frames = 0;
  cv::Mat last;
  auto onCloud = [&](const sensor_msgs::PointCloud2::ConstPtr& msg) {
    fleet_mapping::DepthImage depth;
    std::string why;
    if (!fleet_mapping::ros_conv::depthFromPointCloud2(*msg, depth, why)) {
      ROS_WARN_THROTTLE(5.0, "depth_view: skipping cloud: %s", why.c_str());
      return;
    }
    const cv::Mat picture = fleet_mapping::colorizeDepth(depth, min_depth, max_depth);
    pub.publish(fleet_mapping::ros_conv::toBgrImageMsg(picture, msg->header));
    ++frames;
    last = picture;
    const ros::WallTime now = ros::WallTime::now();
    if (!save_path.empty() && (now - last_save).toSec() >= save_period) {
      if (!fleet_mapping::writeImageAtomically(save_path, picture))
        ROS_WARN_THROTTLE(10.0, "depth_view: cannot write %s", save_path.c_str());
      last_save = now;
    }
  };
  ros::Subscriber sub = nh.subscribe<sensor_msgs::PointCloud2>("points", 2, onCloud);
  ros::spin();
  if (!save_path.empty() && !last.empty()) fleet_mapping::writeImageAtomically(save_path, last);
  ROS_INFO("depth_view: %u frames shown", frames);
  return 0;
}
