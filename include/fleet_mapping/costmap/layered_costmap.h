#pragma once
// The master costmap and its layers, updated as costmap_2d does: every enabled layer grows the bounds, the
// master is reset inside them, then every enabled layer writes its costs there, in order, inflation last.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fleet_mapping/costmap/costmap.h"
#include "fleet_mapping/costmap/layer.h"

namespace fleet_mapping {
namespace costmap {

class LayeredCostmap {
 public:
  explicit LayeredCostmap(bool track_unknown = true);

  // Adds a layer (initialises it with this name); inflating layers stay after all the others.
  void addLayer(const std::shared_ptr<Layer>& layer, const std::string& name);
  const std::vector<std::shared_ptr<Layer>>& layers() const { return layers_; }
  // New master geometry: reset to the default value, then every layer's matchSize().
  void resizeMap(const GridGeometry& g);
  // One update cycle; returns the master cells it rewrote (empty when nothing changed).
  CellBox updateMap(double robot_x, double robot_y, double robot_yaw);

  void setFootprint(const std::vector<Eigen::Vector2d>& polygon);  // metres, robot frame; then onFootprintChanged
  const std::vector<Eigen::Vector2d>& footprint() const { return footprint_; }
  double inscribedRadius() const { return inscribed_; }
  double circumscribedRadius() const { return circumscribed_; }

  const Costmap& costmap() const { return master_; }
  uint8_t defaultValue() const { return default_; }
  bool isCurrent() const;  // every enabled layer is current
  // Where a layer's contract breach (shrinking bounds) is reported; stderr by default.
  void setWarningSink(std::function<void(const std::string&)> sink) { warn_ = std::move(sink); }

 private:
  Costmap master_;
  uint8_t default_;
  std::vector<std::shared_ptr<Layer>> layers_;
  std::vector<Eigen::Vector2d> footprint_;
  double inscribed_ = 0.0, circumscribed_ = 0.0;
  std::function<void(const std::string&)> warn_;
};

}  // namespace costmap
}  // namespace fleet_mapping
