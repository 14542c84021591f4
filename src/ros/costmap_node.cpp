#include "fleet_mapping/ros/costmap_node.h"

#include <map_msgs/OccupancyGridUpdate.h>
#include <nav_msgs/OccupancyGrid.h>

#include <sstream>

#include "fleet_mapping/common/pose_lift.h"
#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/ros/conversions.h"
#include "fleet_mapping/ros/params.h"

namespace fleet_mapping {

CostmapNode::CostmapNode(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh),
      pnh_(pnh),
      loader_("fleet_mapping", "fleet_mapping::costmap::Layer"),
      tf_("costmap", nh, pnh, {0.0, 1.0, 0.05, false}) {
  const ros_conv::RosParamSource params(pnh_);
  bool track_unknown = true;
  params.read("track_unknown_space", track_unknown);
  layered_ = std::make_unique<costmap::LayeredCostmap>(track_unknown);
  layered_->setWarningSink([](const std::string& w) { ROS_WARN_THROTTLE(1.0, "costmap: %s", w.c_str()); });
  const std::string prefix = ros_conv::tfPrefixForNamespace(nh_.getNamespace());
  global_frame_ = prefix + "map", base_frame_ = prefix + "base_link";
  params.read("global_frame", global_frame_);
  params.read("robot_base_frame", base_frame_);
  double rate = 5.0;
  params.read("update_frequency", rate);
  require(rate > 0.0, "~update_frequency", "must be > 0 Hz");
  loadPlugins();
  layered_->setFootprint(readFootprint());
  // Every new reader gets the costmap whole at once, as costmap_2d's publisher does (a latched copy could be
  // older than the updates that follow it).
  auto connect = [this](const ros::SingleSubscriberPublisher& p) {
    if (ever_published_) p.publish(ros_conv::toOccupancyGridMsg(costmap::toOccupancy(layered_->costmap()), global_frame_, ros::Time::now()));
  };
  costmap_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("costmap", 1, connect);
  update_pub_ = nh_.advertise<map_msgs::OccupancyGridUpdate>("costmap_updates", 10);
  timer_ = nh_.createTimer(ros::Duration(1.0 / rate), [this](const ros::TimerEvent&) { update(); });
  ROS_INFO("costmap: %zu layers, footprint inscribed %.3f m / circumscribed %.3f m, frames %s / %s",
           layered_->layers().size(), layered_->inscribedRadius(), layered_->circumscribedRadius(),
           global_frame_.c_str(), base_frame_.c_str());
}

void CostmapNode::loadPlugins() {
  XmlRpc::XmlRpcValue list;
  if (!pnh_.getParam("plugins", list)) throw SettingsError("~plugins: not set (a list of {name, type})");
  require(list.getType() == XmlRpc::XmlRpcValue::TypeArray, "~plugins", "must be a list of {name, type}");
  for (int i = 0; i < list.size(); ++i) {
    XmlRpc::XmlRpcValue& entry = list[i];
    require(entry.getType() == XmlRpc::XmlRpcValue::TypeStruct && entry.hasMember("name") && entry.hasMember("type") &&
                entry["name"].getType() == XmlRpc::XmlRpcValue::TypeString &&
                entry["type"].getType() == XmlRpc::XmlRpcValue::TypeString,
            "~plugins[" + std::to_string(i) + "]", "needs a name and a type (strings)");
    const std::string name = entry["name"], type = entry["type"];
    std::shared_ptr<costmap::Layer> layer;
    try {
      layer = std::shared_ptr<costmap::Layer>(loader_.createUniqueInstance(type));
    } catch (const pluginlib::PluginlibException& e) {
      std::ostringstream known;
      for (const std::string& c : loader_.getDeclaredClasses()) known << " " << c;
      throw SettingsError("~plugins: layer '" + name + "' has type '" + type + "', which cannot be loaded (" + e.what() +
                          "); the layers there are:" + known.str());
    }
    layered_->addLayer(layer, name);
    ROS_INFO("costmap: layer '%s' (%s)", name.c_str(), type.c_str());
  }
}

namespace {

// A footprint parameter as text for the one parser: a string as it is, a list of [x, y] lists written out.
std::string footprintText(XmlRpc::XmlRpcValue& raw) {
  if (raw.getType() == XmlRpc::XmlRpcValue::TypeString) return static_cast<std::string>(raw);
  if (raw.getType() != XmlRpc::XmlRpcValue::TypeArray) return "(not a list)";
  std::ostringstream out;
  out << "[";
  for (int i = 0; i < raw.size(); ++i) {
    out << (i ? ", [" : "[");
    for (int j = 0; raw[i].getType() == XmlRpc::XmlRpcValue::TypeArray && j < raw[i].size(); ++j) {
      XmlRpc::XmlRpcValue& v = raw[i][j];
      out << (j ? ", " : "");
      if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) out << static_cast<double>(v);
      else if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) out << static_cast<int>(v);
      else out << "?";
    }
    out << "]";
  }
  out << "]";
  return out.str();
}

}  // namespace

// ~footprint ([[x, y], ...], as text or a list), else ~robot_radius, else the URDF's footprint; then padded.
costmap::Polygon CostmapNode::readFootprint() const {
  costmap::Polygon p;
  std::string why;
  XmlRpc::XmlRpcValue raw;
  double radius = 0.0, padding = 0.0;
  pnh_.param("footprint_padding", padding, padding);
  require(padding >= 0.0 && padding < 1.0, "~footprint_padding", "must be in [0, 1) m");
  if (pnh_.getParam("footprint", raw)) {
    if (!costmap::parseFootprint(footprintText(raw), p, why)) throw SettingsError("~footprint: " + why);
  } else if (pnh_.getParam("robot_radius", radius)) {
    require(radius > 0.0, "~robot_radius", "must be > 0 m");
    return costmap::circleFootprint(radius + padding);  // a circle grows by its radius
  } else if (const auto m = ros_conv::robotModelOf(nh_)) {
    std::string from = "circumscribed";  // a robot that turns on the spot sweeps this circle
    pnh_.param<std::string>("footprint_from_urdf", from, from);
    require(from == "circumscribed" || from == "polygon", "~footprint_from_urdf", "circumscribed or polygon");
    if (from == "polygon") p.assign(m->footprint.begin(), m->footprint.end());
    else return costmap::circleFootprint(m->footprintRadius() + padding);
    why = costmap::footprintProblem(p);
    if (!why.empty()) throw SettingsError("robot_description footprint: " + why);
  } else {
    throw SettingsError("~footprint: no footprint, robot_radius or robot_description");
  }
  return padding > 0.0 ? costmap::padFootprint(p, padding) : p;
}

void CostmapNode::update() {
  std::string why;
  const auto pose = tf_.latest(global_frame_, base_frame_, why);
  if (!pose)  // the static and inflation layers do not need it
    ROS_WARN_THROTTLE(10.0, "costmap: no robot pose (%s): layers get (0, 0, 0)", why.c_str());
  const Pose2D robot = pose ? flattenPose(*pose) : Pose2D{};
  costmap::CellBox box;
  try {
    const auto t0 = SteadyClock::now();
    box = layered_->updateMap(robot.x, robot.y, robot.yaw);
    timings_.since("update", t0);
  } catch (const std::exception& e) {  // a layer refused its input: what was published stays
    ROS_ERROR_THROTTLE(10.0, "costmap: update failed (%s); the last costmap stays", e.what());
    return;
  }
  const costmap::Costmap& c = layered_->costmap();
  if (c.width() <= 0) return;  // no layer has sized it yet (no map)
  if (!ever_published_ || !c.geometry().sameGeometry(published_)) {
    ROS_INFO("costmap: new size %dx%d cells of %.3f m (%.1f m x %.1f m)", c.width(), c.height(), c.resolution(),
             c.width() * c.resolution(), c.height() * c.resolution());
    return publishFull();
  }
  if (!box.empty()) update_pub_.publish(ros_conv::toOccupancyGridUpdateMsg(costmap::toPatch(c, box), global_frame_, ros::Time::now()));
}

void CostmapNode::publishFull() {
  const costmap::Costmap& c = layered_->costmap();
  costmap_pub_.publish(ros_conv::toOccupancyGridMsg(costmap::toOccupancy(c), global_frame_, ros::Time::now()));
  published_ = c.geometry();
  ever_published_ = true;
}

}  // namespace fleet_mapping
