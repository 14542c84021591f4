#pragma once
// The ROS parameter server as a ParamSource, plus the few parameter helpers nodes share.
#include <ros/node_handle.h>

#include <optional>
#include <string>

#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/robot/robot_model.h"

namespace fleet_mapping {
namespace ros_conv {

class RosParamSource : public ParamSource {
 public:
  explicit RosParamSource(const ros::NodeHandle& nh) : nh_(nh) {}
  bool get(const std::string& key, double& v) const override;
  bool get(const std::string& key, int& v) const override;
  bool get(const std::string& key, bool& v) const override;
  bool get(const std::string& key, std::string& v) const override;
  bool get(const std::string& key, std::vector<double>& v) const override;
  bool get(const std::string& key, std::vector<std::string>& v) const override;

 private:
  template <class T>
  bool typed(const std::string& key, T& v, const char* expected) const;
  ros::NodeHandle nh_;
};

// "robot1/" for namespace "/robot1", "" for the root namespace: the TF prefix of a robot's frames.
std::string tfPrefixForNamespace(const std::string& ns);

// The robot described by robot_description in nh's namespace, its links carrying that namespace's TF prefix;
// nullopt when the parameter is not set. Throws robot::RobotModelError on a bad description.
std::optional<robot::RobotModel> robotModelOf(const ros::NodeHandle& nh);

}  // namespace ros_conv
}  // namespace fleet_mapping
