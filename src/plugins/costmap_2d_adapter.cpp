// A costmap_2d::Layer (move_base's costmaps) that runs any fleet_mapping costmap layer: `layer_type` under the
// layer's parameters names it (a fleet_mapping::costmap::Layer plugin, this package's or a third party's), and the
// adapter keeps a fleet_mapping master of costmap_2d's geometry to run it on. Built only where costmap_2d exists.
#include <costmap_2d/costmap_2d.h>
#include <costmap_2d/layer.h>
#include <costmap_2d/layered_costmap.h>
#include <pluginlib/class_list_macros.hpp>
#include <pluginlib/class_loader.hpp>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <algorithm>
#include <memory>

#include "fleet_mapping/costmap/layered_costmap.h"
#include "fleet_mapping/ros/layer_callbacks.h"

namespace fleet_mapping {
namespace plugins {

namespace fc = fleet_mapping::costmap;

class Costmap2DLayer : public costmap_2d::Layer {
 public:
  void updateBounds(double x, double y, double yaw, double* min_x, double* min_y, double* max_x,
                    double* max_y) override {
    if (!layer_) return;
    queue_.callAvailable();  // the wrapped layer's messages, here in costmap_2d's update thread
    syncGeometry();
    fc::Bounds b;
    if (*min_x <= *max_x && *min_y <= *max_y) b.include(*min_x, *min_y), b.include(*max_x, *max_y);
    layer_->updateBounds(x, y, yaw, b);
    if (b.empty()) return;
    *min_x = std::min(*min_x, b.min_x), *min_y = std::min(*min_y, b.min_y);
    *max_x = std::max(*max_x, b.max_x), *max_y = std::max(*max_y, b.max_y);
  }

  // The wrapped layer writes into a copy of costmap_2d's master inside the box, copied back.
  void updateCosts(costmap_2d::Costmap2D& master, int min_i, int min_j, int max_i, int max_j) override {
    if (!layer_ || !masterGeometry().sameGeometry(work_.geometry())) return;
    const fc::CellBox box = fc::CellBox{min_i, min_j, max_i, max_j}.clipped(work_.width(), work_.height());
    if (box.empty()) return;
    copyBox(master.getCharMap(), work_.costs().data(), box);
    layer_->updateCosts(work_, box);
    copyBox(work_.costs().data(), master.getCharMap(), box);
    current_ = layer_->isCurrent();
  }

  void matchSize() override { adopt(masterGeometry()); }
  void reset() override {
    if (layer_) layer_->reset();
  }
  void activate() override {
    if (layer_) layer_->activate();
  }
  void deactivate() override {
    if (layer_) layer_->deactivate();
  }
  void onFootprintChanged() override {
    std::vector<Eigen::Vector2d> polygon;
    for (const auto& p : getFootprint()) polygon.emplace_back(p.x, p.y);
    if (polygon.size() >= 3) shadow_.setFootprint(polygon);
  }

 protected:
  void onInitialize() override {
    ros::NodeHandle nh("~/" + name_);
    nh.param("enabled", enabled_, true);  // costmap_2d skips a layer whose enabled_ is false (its default)
    std::string type;
    if (!nh.getParam("layer_type", type)) {
      ROS_ERROR("costmap layer %s: set ~%s/layer_type to a fleet_mapping layer (e.g. fleet_mapping::StaticLayer)",
                name_.c_str(), name_.c_str());
      return;
    }
    try {
      layer_ = std::shared_ptr<fc::Layer>(loader().createUniqueInstance(type));
    } catch (const pluginlib::PluginlibException& e) {
      std::string known;
      for (const std::string& c : loader().getDeclaredClasses()) known += " " + c;
      ROS_ERROR("costmap layer %s: no fleet_mapping layer '%s' (there are:%s): %s", name_.c_str(), type.c_str(),
                known.c_str(), e.what());
      return;
    }
    adopt(masterGeometry());
    onFootprintChanged();
    ros_conv::layerCallbackQueue() = &queue_;
    shadow_.addLayer(layer_, name_);  // its parameters live where costmap_2d's layers keep theirs: ~<name>/
    ros_conv::layerCallbackQueue() = nullptr;
    current_ = true;
  }

 private:
  static pluginlib::ClassLoader<fc::Layer>& loader() {  // outlives every layer it made
    static pluginlib::ClassLoader<fc::Layer> l("fleet_mapping", "fleet_mapping::costmap::Layer");
    return l;
  }

  GridGeometry masterGeometry() const {
    const costmap_2d::Costmap2D& m = *layered_costmap_->getCostmap();
    GridGeometry g;
    g.width = static_cast<int>(m.getSizeInCellsX()), g.height = static_cast<int>(m.getSizeInCellsY());
    g.resolution = m.getResolution(), g.origin = {m.getOriginX(), m.getOriginY()};
    return g;
  }
  // The wrapped layer sized its grid (a static layer given a new map): costmap_2d's master follows, as costmap_2d's
  // own static layer makes it (not a rolling window). Else the wrapped layer follows the master when that changed.
  void syncGeometry() {
    const GridGeometry wanted = shadow_.costmap().geometry(), master = masterGeometry();
    if (!wanted.sameGeometry(work_.geometry()) && wanted.width > 0 && wanted.yaw == 0.0 && !layered_costmap_->isRolling()) {
      layered_costmap_->resizeMap(wanted.width, wanted.height, wanted.resolution, wanted.origin.x(), wanted.origin.y(),
                                  true);  // then matchSize(): adopt()
      return;
    }
    if (!master.sameGeometry(work_.geometry())) adopt(master);
  }
  void adopt(const GridGeometry& g) {  // work_ keeps the geometry last given to the wrapped layer
    work_.resize(g, fc::kNoInformation);
    shadow_.resizeMap(g);
  }
  void copyBox(const uint8_t* from, uint8_t* to, const fc::CellBox& box) const {
    for (int y = box.y0; y < box.y1; ++y) std::copy_n(from + work_.index(box.x0, y), box.width(), to + work_.index(box.x0, y));
  }

  fc::LayeredCostmap shadow_;  // gives the wrapped layer its parent: geometry and footprint
  fc::Costmap work_;
  ros::CallbackQueue queue_;  // the wrapped layer's subscriptions
  std::shared_ptr<fc::Layer> layer_;
};

}  // namespace plugins
}  // namespace fleet_mapping

PLUGINLIB_EXPORT_CLASS(fleet_mapping::plugins::Costmap2DLayer, costmap_2d::Layer)
