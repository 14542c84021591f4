#pragma once
// costmap_2d's layer contract without ROS: a layer first widens the bounds it needs updated (updateBounds may
// only grow them), then writes its costs into the master, and only inside the box it is given (updateCosts).
// Layers are loaded by name through pluginlib (base class fleet_mapping::costmap::Layer).
#include <string>

#include "fleet_mapping/costmap/costmap.h"

namespace fleet_mapping {
namespace costmap {

class LayeredCostmap;

// Map-frame metres; starts empty (min > max) and only grows.
struct Bounds {
  double min_x = 1e30, min_y = 1e30, max_x = -1e30, max_y = -1e30;

  bool empty() const { return min_x > max_x || min_y > max_y; }
  void include(double x, double y);
  void include(const Bounds& b);
  bool contains(const Bounds& b) const;  // true when b adds nothing to this
  static Bounds everything();
};

class Layer {
 public:
  virtual ~Layer() = default;

  // Called once by the LayeredCostmap that owns it; then onInitialize().
  void initialize(LayeredCostmap* parent, const std::string& name);
  // Grow bounds by the region this layer needs rewritten (robot pose in the map frame).
  virtual void updateBounds(double robot_x, double robot_y, double robot_yaw, Bounds& bounds) = 0;
  // Write costs into master, only inside box (already clipped to the master).
  virtual void updateCosts(Costmap& master, const CellBox& box) = 0;
  virtual void matchSize() {}          // the master was resized
  virtual void reset() {}              // forget what was seen
  virtual void onFootprintChanged() {}
  virtual bool inflates() const { return false; }  // inflation layers run after all others

  // A deactivated layer is skipped by every update (costmap_2d's enabled flag) until activated again.
  void activate() { enabled_ = true, onActivate(); }
  void deactivate() { enabled_ = false, onDeactivate(); }
  bool enabled() const { return enabled_; }
  bool isCurrent() const { return current_; }  // its data is recent enough to plan on
  const std::string& name() const { return name_; }

 protected:
  virtual void onInitialize() {}
  virtual void onActivate() {}
  virtual void onDeactivate() {}

  LayeredCostmap* parent_ = nullptr;
  std::string name_;
  bool current_ = true;
  bool enabled_ = true;
};

}  // namespace costmap
}  // namespace fleet_mapping
