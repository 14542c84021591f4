#include "fleet_mapping/ros/conversions.h"

#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>
#include <algorithm>
#include <cstring>

namespace fleet_mapping {
namespace ros_conv {

std_msgs::Header header(const std::string& frame, const ros::Time& stamp) {
  std_msgs::Header h;
  h.frame_id = frame;
  h.stamp = stamp;
  return h;
}

sensor_msgs::PointCloud2 toPointCloud2(const DepthImage& image, const PinholeIntrinsics& k,
                                       const std::string& frame, const ros::Time& stamp) {
  sensor_msgs::PointCloud2 msg;
  msg.header = header(frame, stamp);
  sensor_msgs::PointCloud2Modifier mod(msg);
  // x, y, z float32 with no padding: 12 bytes a point (a 640x480 frame is 3.7 MB, not 4.9 MB)
  mod.setPointCloud2Fields(3, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32,
                           "z", 1, sensor_msgs::PointField::FLOAT32);
  mod.resize(static_cast<size_t>(image.width) * image.height);
  msg.width = image.width;
  msg.height = image.height;
  msg.row_step = msg.width * msg.point_step;
  msg.is_dense = false;
  sensor_msgs::PointCloud2Iterator<float> x(msg, "x"), y(msg, "y"), z(msg, "z");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u, ++x, ++y, ++z) {
      const float d = image.at(u, v);
      const bool ok = std::isfinite(d);
      *x = ok ? static_cast<float>((u - k.cx) / k.fx * d) : nan;
      *y = ok ? static_cast<float>((v - k.cy) / k.fy * d) : nan;
      *z = ok ? d : nan;
    }
  }
  return msg;
}

sensor_msgs::PointCloud2 toPointCloud2(const std::vector<Eigen::Vector3f>& points, const std::string& frame,
                                       const ros::Time& stamp) {
  sensor_msgs::PointCloud2 msg;
  msg.header = header(frame, stamp);
  sensor_msgs::PointCloud2Modifier mod(msg);
  mod.setPointCloud2Fields(3, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32,
                           "z", 1, sensor_msgs::PointField::FLOAT32);
  mod.resize(points.size());
  std::memcpy(msg.data.data(), points.data(), points.size() * 12);
  msg.is_dense = true;
  return msg;
}

bool depthFromPointCloud2(const sensor_msgs::PointCloud2& cloud, DepthImage& out, std::string& why) {
  if (cloud.height <= 1) return why = "cloud is not organised (height " + std::to_string(cloud.height) + ")", false;
  const sensor_msgs::PointField* zf = nullptr;
  for (const auto& f : cloud.fields)
    if (f.name == "z") zf = &f;
  if (!zf || zf->datatype != sensor_msgs::PointField::FLOAT32) return why = "cloud has no float32 z field", false;
  const size_t need = static_cast<size_t>(cloud.row_step) * cloud.height;
  if (cloud.data.size() < need || cloud.row_step < cloud.width * cloud.point_step ||
      zf->offset + 4 > cloud.point_step)
    return why = "cloud data is shorter than width * height * point_step", false;
  out = DepthImage(cloud.width, cloud.height);
  for (uint32_t v = 0; v < cloud.height; ++v) {
    for (uint32_t u = 0; u < cloud.width; ++u) {
      float z;
      std::memcpy(&z, &cloud.data[v * cloud.row_step + u * cloud.point_step + zf->offset], 4);
      out.at(u, v) = z;
    }
  }
  return true;
}

bool pointViewOf(const sensor_msgs::PointCloud2& cloud, PointView& view, std::string& why) {
  const sensor_msgs::PointField* f[3] = {nullptr, nullptr, nullptr};
  for (const auto& field : cloud.fields)
    for (int i = 0; i < 3; ++i)
      if (field.name == std::string(1, static_cast<char>('x' + i))) f[i] = &field;
  for (int i = 0; i < 3; ++i) {
    if (!f[i]) return why = "cloud has no '" + std::string(1, static_cast<char>('x' + i)) + "' field", false;
    if (f[i]->datatype != sensor_msgs::PointField::FLOAT32 || f[i]->offset + 4 > cloud.point_step)
      return why = "cloud field '" + f[i]->name + "' is not float32 inside point_step", false;
  }
  if (cloud.is_bigendian) return why = "big-endian clouds are not supported", false;
  const size_t n = static_cast<size_t>(cloud.width) * cloud.height;
  if (cloud.row_step != cloud.width * cloud.point_step || cloud.data.size() < n * cloud.point_step)
    return why = "cloud data does not match width * height * point_step", false;
  view.data = cloud.data.data();
  view.count = n;
  view.stride = cloud.point_step;
  view.x_offset = f[0]->offset, view.y_offset = f[1]->offset, view.z_offset = f[2]->offset;
  return true;
}

nav_msgs::OccupancyGrid toOccupancyGridMsg(const OccupancyGridData& g, const std::string& frame,
                                           const ros::Time& stamp) {
  nav_msgs::OccupancyGrid msg;
  msg.header = header(frame, stamp);
  msg.info.map_load_time = stamp;
  msg.info.resolution = static_cast<float>(g.resolution);
  msg.info.width = g.width;
  msg.info.height = g.height;
  msg.info.origin = toPose({g.origin.x(), g.origin.y(), g.yaw});
  msg.data = g.data;
  return msg;
}

bool fromOccupancyGridMsg(const nav_msgs::OccupancyGrid& msg, OccupancyGridData& g, std::string& why) {
  if (!(msg.info.resolution >= 1e-3f && msg.info.resolution <= 10.0f))
    return why = "resolution " + std::to_string(msg.info.resolution) + " m is outside 0.001..10 m", false;
  if (msg.data.size() != static_cast<size_t>(msg.info.width) * msg.info.height)
    return why = "data.size() != width * height", false;
  const Pose2D o = toPose2D(msg.info.origin);
  if (!std::isfinite(o.x) || !std::isfinite(o.y) || !std::isfinite(o.yaw)) return why = "origin is not finite", false;
  g.width = msg.info.width;
  g.height = msg.info.height;
  g.resolution = msg.info.resolution;
  g.origin = Eigen::Vector2d(o.x, o.y);
  g.yaw = std::abs(o.yaw) < 1e-9 ? 0.0 : o.yaw;
  g.data = msg.data;
  return true;
}

map_msgs::OccupancyGridUpdate toOccupancyGridUpdateMsg(const costmap::GridPatch& p, const std::string& frame,
                                                       const ros::Time& stamp) {
  map_msgs::OccupancyGridUpdate msg;
  msg.header = header(frame, stamp);
  msg.x = p.x, msg.y = p.y, msg.width = static_cast<uint32_t>(p.width), msg.height = static_cast<uint32_t>(p.height);
  msg.data = p.data;
  return msg;
}

costmap::GridPatch fromOccupancyGridUpdateMsg(const map_msgs::OccupancyGridUpdate& msg) {
  // Sizes beyond int are made negative-proof: such a patch fails problemFor() instead of wrapping.
  auto clampInt = [](int64_t v) { return static_cast<int>(std::max<int64_t>(-1, std::min<int64_t>(v, 1 << 30))); };
  return {clampInt(msg.x), clampInt(msg.y), clampInt(msg.width), clampInt(msg.height), msg.data};
}

sensor_msgs::Image toDepthImageMsg(const DepthImage& image, const std::string& frame, const ros::Time& stamp) {
  sensor_msgs::Image msg;
  msg.header = header(frame, stamp);
  msg.width = image.width;
  msg.height = image.height;
  msg.encoding = "32FC1";
  msg.step = image.width * 4;
  msg.data.resize(image.depth.size() * 4);
  std::memcpy(msg.data.data(), image.depth.data(), msg.data.size());
  return msg;
}

sensor_msgs::CameraInfo toCameraInfo(const PinholeIntrinsics& k, const std::string& frame,
                                     const ros::Time& stamp) {
  sensor_msgs::CameraInfo info;
  info.header = header(frame, stamp);
  info.width = k.width;
  info.height = k.height;
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  info.K = {k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {k.fx, 0, k.cx, 0, 0, k.fy, k.cy, 0, 0, 0, 1, 0};
  return info;
}

sensor_msgs::Image toBgrImageMsg(const cv::Mat& bgr, const std_msgs::Header& h) {
  sensor_msgs::Image img;
  img.header = h;
  img.width = bgr.cols;
  img.height = bgr.rows;
  img.encoding = "bgr8";
  img.step = bgr.cols * 3;
  const cv::Mat dense = bgr.isContinuous() ? bgr : bgr.clone();
  img.data.assign(dense.data, dense.data + dense.total() * 3);
  return img;
}

geometry_msgs::Point toPoint(const Eigen::Vector2d& p, double z) {
  geometry_msgs::Point q;
  q.x = p.x(), q.y = p.y(), q.z = z;
  return q;
}

geometry_msgs::Pose toPose(const Pose2D& p) {
  geometry_msgs::Pose out;
  out.position.x = p.x;
  out.position.y = p.y;
  out.orientation.z = std::sin(0.5 * p.yaw);
  out.orientation.w = std::cos(0.5 * p.yaw);
  return out;
}

Pose2D toPose2D(const geometry_msgs::Pose& p) {
  const auto& q = p.orientation;
  const double yaw = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
  return {p.position.x, p.position.y, yaw};
}

Pose2D toPose2D(const geometry_msgs::Transform& t) {
  geometry_msgs::Pose p;
  p.position.x = t.translation.x, p.position.y = t.translation.y, p.position.z = t.translation.z;
  p.orientation = t.rotation;
  return toPose2D(p);
}

geometry_msgs::TransformStamped toTransform(const Pose2D& p, const std::string& parent, const std::string& child,
                                            const ros::Time& stamp) {
  geometry_msgs::TransformStamped t;
  t.header = header(parent, stamp);
  t.child_frame_id = child;
  const geometry_msgs::Pose pose = toPose(p);
  t.transform.translation.x = pose.position.x;
  t.transform.translation.y = pose.position.y;
  t.transform.rotation = pose.orientation;
  return t;
}

}  // namespace ros_conv
}  // namespace fleet_mapping
