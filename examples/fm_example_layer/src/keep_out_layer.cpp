// Keep-out zones: map-frame rectangles under ~<name>/zones ([[x0, y0, x1, y1], ...]), lethal in the master.
#include <fleet_mapping/costmap/cost_values.h>
#include <fleet_mapping/costmap/layer.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>

#include <algorithm>
#include <vector>

namespace fm_example {

namespace fc = fleet_mapping::costmap;

class KeepOutLayer : public fc::Layer {
 public:
  // The zones are asked for once; after that they are rewritten wherever another layer's update reaches them.
  void updateBounds(double, double, double, fc::Bounds& bounds) override {
    if (!fresh_) return;
    for (const fc::Bounds& z : zones_) bounds.include(z);
    fresh_ = false;
  }
  void updateCosts(fc::Costmap& master, const fc::CellBox& box) override {
    for (const fc::Bounds& z : zones_) {
      const fc::CellBox cells = master.cellsCovering({z.min_x, z.min_y}, {z.max_x, z.max_y});
      const fc::CellBox inside{std::max(cells.x0, box.x0), std::max(cells.y0, box.y0), std::min(cells.x1, box.x1),
                               std::min(cells.y1, box.y1)};
      master.fill(inside, fc::kLethal);
    }
  }
  void matchSize() override { fresh_ = true; }
  void reset() override { fresh_ = true; }

 protected:
  void onInitialize() override {
    ros::NodeHandle nh("~/" + name());
    XmlRpc::XmlRpcValue list;
    if (nh.getParam("zones", list) && list.getType() == XmlRpc::XmlRpcValue::TypeArray)
      for (int i = 0; i < list.size(); ++i) addZone(list[i]);
    ROS_INFO("keep-out layer %s: %zu zones", name().c_str(), zones_.size());
  }

 private:
  static bool number(XmlRpc::XmlRpcValue& v, double& out) {
    if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) return out = static_cast<int>(v), true;
    if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) return out = static_cast<double>(v), true;
    return false;
  }
  // [x0, y0, x1, y1] in the map frame; anything else is reported and skipped.
  void addZone(XmlRpc::XmlRpcValue& z) {
    double c[4];
    bool ok = z.getType() == XmlRpc::XmlRpcValue::TypeArray && z.size() == 4;
    for (int k = 0; ok && k < 4; ++k) ok = number(z[k], c[k]);
    if (!ok) {
      ROS_ERROR("keep-out layer %s: a zone is not [x0, y0, x1, y1]: skipped", name().c_str());
      return;
    }
    fc::Bounds b;
    b.include(c[0], c[1]), b.include(c[2], c[3]);
    zones_.push_back(b);
  }

  std::vector<fc::Bounds> zones_;
  bool fresh_ = true;
};

}  // namespace fm_example

PLUGINLIB_EXPORT_CLASS(fm_example::KeepOutLayer, fleet_mapping::costmap::Layer)
