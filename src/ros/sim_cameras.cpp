#include "fleet_mapping/ros/sim_cameras.h"

#include <sensor_msgs/CameraInfo.h>
#include <tf2_eigen/tf2_eigen.h>

#include "fleet_mapping/BoxDetectionArray.h"
#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/ros/box_detection_conversions.h"
#include "fleet_mapping/ros/conversions.h"
#include "fleet_mapping/ros/params.h"

namespace fleet_mapping {
namespace {

sim::BoxDetectorSettings readDetectorSettings(const ros_conv::RosParamSource& p) {
  sim::BoxDetectorSettings s;
  p.read("pixel_noise_px", s.pixel_noise_px);
  p.read("dropout_probability", s.dropout_probability);
  p.read("false_detection_rate", s.false_detection_rate);
  p.read("min_visible_corners", s.min_visible_corners);
  int seed = static_cast<int>(s.seed);
  p.read("detector_seed", seed);
  s.seed = static_cast<uint64_t>(seed);
  return s;
}

std::string opticalFrame(const sim::InfrastructureCamera& c) { return c.name + "_optical_frame"; }

}  // namespace

SimCameras::SimCameras(ros::NodeHandle nh, ros::NodeHandle pnh, sim::Simulation& sim, const std::string& world_frame,
                       tf2_ros::StaticTransformBroadcaster& static_tf)
    : sim_(sim), world_frame_(world_frame) {
  const ros_conv::RosParamSource p(ros::NodeHandle(pnh, "cameras"));
  double rate = 1.0 / period_;
  p.read("rate_hz", rate);
  require(rate > 0.0 && rate <= 100.0, "~cameras/rate_hz", "must be in (0, 100] Hz");
  period_ = 1.0 / rate;
  detector_ = std::make_unique<sim::BoxDetector>(readDetectorSettings(p));
  std::vector<geometry_msgs::TransformStamped> frames;
  for (const sim::InfrastructureCamera& c : sim_.world().cameras) {
    ros::NodeHandle cn(nh, "cameras/" + c.name);
    detections_.push_back(cn.advertise<BoxDetectionArray>("detections", 5));
    infos_.push_back(cn.advertise<sensor_msgs::CameraInfo>("camera_info", 5, true));
    geometry_msgs::TransformStamped t = tf2::eigenToTransform(sim::cameraModelOf(c).world_T_optical);
    t.header.frame_id = world_frame_, t.child_frame_id = opticalFrame(c);
    frames.push_back(t);
  }
  if (!frames.empty()) static_tf.sendTransform(frames);
  move_ = nh.advertiseService("move_object", &SimCameras::onMove, this);
  ROS_INFO("sim: %zu infrastructure camera(s) at %.1f Hz; service %s", detections_.size(), rate,
           move_.getService().c_str());
}

void SimCameras::publishIfDue(const ros::Time& stamp) {
  if (detections_.empty() || sim_.time() + 1e-9 < next_) return;
  next_ += period_;
  const std::vector<sim::Prism> robots = sim_.robotBodies();
  for (size_t i = 0; i < detections_.size(); ++i) {
    const sim::InfrastructureCamera& c = sim_.world().cameras[i];
    BoxDetectionArray out;
    out.header = ros_conv::header(opticalFrame(c), stamp);
    out.image_width = c.width, out.image_height = c.height;
    for (const sim::SimBoxDetection& d : detector_->detect(sim_.world(), sim_.caster(), c, robots)) {
      out.detections.push_back(ros_conv::toBoxDetectionMsg(d.label, d.score, d.pixels, c.width, c.height));
      for (const Eigen::Vector3d& q : d.optical) {
        geometry_msgs::Point pt;
        pt.x = q.x() / d.optical[0].norm(), pt.y = q.y() / d.optical[0].norm(), pt.z = q.z() / d.optical[0].norm();
        out.detections.back().keypoints_3d.push_back(pt);  // up to scale, as Objectron gives them
      }
    }
    detections_[i].publish(out);
    infos_[i].publish(ros_conv::toCameraInfo(sim::cameraModelOf(c).k, opticalFrame(c), stamp));
  }
}

bool SimCameras::onMove(MoveObject::Request& req, MoveObject::Response& res) {
  res.success = sim_.moveObject(req.name, req.x, req.y, req.yaw);
  res.message = res.success ? "moved" : "no object named '" + req.name + "' (or a non-finite pose)";
  if (res.success) ROS_INFO("sim: moved %s to (%.2f, %.2f, yaw %.2f)", req.name.c_str(), req.x, req.y, req.yaw);
  else ROS_WARN("sim: move_object: %s", res.message.c_str());
  return true;
}

}  // namespace fleet_mapping
