// costmap_2d's inflation layer as a plugin (fleet_mapping::InflationLayer); parameters under ~<name>/:
// inflation_radius, cost_scaling_factor, inflate_unknown, enabled.
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>

#include "fleet_mapping/costmap/costmap_params.h"
#include "fleet_mapping/ros/params.h"

namespace fleet_mapping {
namespace plugins {

class InflationLayer : public costmap::InflationLayer {
 protected:
  void onInitialize() override {
    const ros_conv::RosParamSource p(ros::NodeHandle("~/" + name()));
    setSettings(costmap::readInflationSettings(p));
    bool enabled = true;
    p.read("enabled", enabled);
    if (!enabled) deactivate();
  }
};

}  // namespace plugins
}  // namespace fleet_mapping

PLUGINLIB_EXPORT_CLASS(fleet_mapping::plugins::InflationLayer, fleet_mapping::costmap::Layer)
