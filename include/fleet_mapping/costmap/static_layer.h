#pragma once
// costmap_2d's static layer: a map (nav_msgs/OccupancyGrid content) becomes costs, whole maps and
// OccupancyGridUpdate patches; the master takes the map's geometry. Only the changed box is rewritten.
#include <array>
#include <string>
#include <vector>

#include "fleet_mapping/costmap/layer.h"

namespace fleet_mapping {
namespace costmap {

struct StaticLayerSettings {
  bool track_unknown_space = true;  // unknown cells stay kNoInformation (else free)
  bool use_maximum = false;         // combine with the master by max (else overwrite, unknown included)
  int lethal_cost_threshold = 100;  // occupancy at or above is lethal
  int unknown_cost_value = -1;      // the occupancy value that means unknown
  bool trinary_costmap = true;      // below the threshold is free (else scaled to 0..254)
  void validate() const;            // throws SettingsError naming the field
};

class StaticLayer : public Layer {
 public:
  explicit StaticLayer(const StaticLayerSettings& s = {});
  void setSettings(const StaticLayerSettings& s);  // re-interprets the map it has

  // A whole map: the master is resized to it when its geometry differs; on the same cells only the cells
  // whose cost changed are rewritten.
  void setMap(const OccupancyGridData& map);
  // A patch: false (why set, nothing changed) when the layer has no map, or it is outside the map or of
  // the wrong size.
  bool applyUpdate(const GridPatch& patch, std::string& why);
  bool hasMap() const { return has_map_; }
  uint8_t interpret(int8_t occupancy) const { return table_[static_cast<uint8_t>(occupancy)]; }

  void updateBounds(double robot_x, double robot_y, double robot_yaw, Bounds& bounds) override;
  void updateCosts(Costmap& master, const CellBox& box) override;
  void matchSize() override;
  void reset() override;

 private:
  uint8_t interpretValue(int8_t occupancy) const;
  void buildTable();
  void markChanged(const CellBox& box);
  void markAll();
  CellBox interpretInto(const int8_t* src, const CellBox& box);
  CellBox allCells() const { return {0, 0, map_.width, map_.height}; }

  StaticLayerSettings s_;
  OccupancyGridData map_;          // the map as received, patches written in
  std::vector<uint8_t> costs_;     // its costs, same cells
  std::array<uint8_t, 256> table_{};  // cost by occupancy value (as uint8)
  CellBox changed_;                // map cells not yet written into the master
  bool has_map_ = false;
};

}  // namespace costmap
}  // namespace fleet_mapping
