#include "fleet_mapping/ros/params.h"

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace ros_conv {

template <class T>
bool RosParamSource::typed(const std::string& key, T& v, const char* expected) const {
  if (!nh_.hasParam(key)) return false;
  T tmp;
  if (!nh_.getParam(key, tmp)) throw SettingsError(nh_.resolveName(key) + ": expected " + expected);
  v = tmp;
  return true;
}

// XmlRpc keeps 1 and 1.0 apart, and roscpp rounds 0.4 to 0 for an int: look at the stored type.
bool RosParamSource::get(const std::string& k, double& v) const {
  XmlRpc::XmlRpcValue x;
  if (!nh_.getParam(k, x)) return false;
  if (x.getType() == XmlRpc::XmlRpcValue::TypeInt) return v = static_cast<int>(x), true;
  if (x.getType() == XmlRpc::XmlRpcValue::TypeDouble) return v = static_cast<double>(x), true;
  throw SettingsError(nh_.resolveName(k) + ": expected a number");
}
bool RosParamSource::get(const std::string& k, int& v) const {
  XmlRpc::XmlRpcValue x;
  if (!nh_.getParam(k, x)) return false;
  if (x.getType() != XmlRpc::XmlRpcValue::TypeInt) throw SettingsError(nh_.resolveName(k) + ": expected an integer");
  v = static_cast<int>(x);
  return true;
}
bool RosParamSource::get(const std::string& k, bool& v) const { return typed(k, v, "true or false"); }
bool RosParamSource::get(const std::string& k, std::string& v) const { return typed(k, v, "a string"); }
bool RosParamSource::get(const std::string& k, std::vector<double>& v) const {
  return typed(k, v, "a list of numbers");
}
bool RosParamSource::get(const std::string& k, std::vector<std::string>& v) const {
  return typed(k, v, "a list of strings");
}

std::string tfPrefixForNamespace(const std::string& ns) {
  std::string s = ns;
  while (!s.empty() && s.front() == '/') s.erase(s.begin());
  while (!s.empty() && s.back() == '/') s.pop_back();
  return s.empty() ? "" : s + "/";
}

std::optional<robot::RobotModel> robotModelOf(const ros::NodeHandle& nh) {
  std::string urdf;
  if (!nh.getParam("robot_description", urdf)) return std::nullopt;
  robot::RobotModelOptions o;
  o.prefix = tfPrefixForNamespace(nh.getNamespace());
  return robot::parseRobotModel(urdf, o);
}

}  // namespace ros_conv
}  // namespace fleet_mapping
