#pragma once
// costmap_2d's inflation: every cell gets the cost of its distance d to the nearest lethal cell: lethal at
// 0, inscribed within the footprint's inscribed radius, else 252 * exp(-cost_scaling_factor * (d - inscribed))
// out to inflation_radius. Distances are exact (Euclidean distance transform) and costs come from a kernel
// cached by squared cell distance; only the changed box (grown by the radius) is re-inflated. The layer keeps
// the whole map's distance field (0 where a cell was lethal): lethal cells added since are measured alone and
// folded in (a few new obstacles cost little), removed ones make their surroundings be measured again.
#include <vector>

#include "fleet_mapping/costmap/distance_field.h"
#include "fleet_mapping/costmap/layer.h"

namespace fleet_mapping {
namespace costmap {

struct InflationSettings {
  double inflation_radius = 0.55;    // m (costmap_2d's default)
  double cost_scaling_factor = 10.0; // 1/m
  bool inflate_unknown = false;      // unknown cells take inflated costs too (else only inscribed and above)
  bool keep_unknown = false;         // unknown cells take no cost at all (a planner keeping clear of unseen space
                                     // measures from every unseen cell, those by a wall too)
  void validate() const;             // throws SettingsError naming the field
};

class InflationLayer : public Layer {
 public:
  explicit InflationLayer(const InflationSettings& s = {});
  void setSettings(const InflationSettings& s);  // re-inflates everything at the next update

  // costmap_2d's cost function; distance in cells.
  uint8_t computeCost(double distance_cells) const;
  int cellRadius() const { return cell_radius_; }
  void setInscribedRadius(double metres);  // normally from the footprint

  void updateBounds(double robot_x, double robot_y, double robot_yaw, Bounds& bounds) override;
  void updateCosts(Costmap& master, const CellBox& box) override;
  void matchSize() override;
  void onFootprintChanged() override;
  void reset() override { need_reinflation_ = true; }
  bool inflates() const override { return true; }

 private:
  void computeKernel();
  void onActivate() override { need_reinflation_ = true; }  // the master changed while it was off
  void measureAll(const Costmap& master);
  void measureChanges(const Costmap& master, const CellBox& box);
  void foldInAdded(const CellBox& added);
  void writeCosts(Costmap& master, const CellBox& box) const;

  InflationSettings s_;
  double resolution_ = 0.0, inscribed_ = 0.0;
  int cell_radius_ = 0;
  std::vector<uint8_t> kernel_;  // cost by squared cell distance, 0 .. (cell_radius_ + 1)^2
  DistanceField field_;          // squared distances over the whole master (valid when field_valid_); 0: lethal
  bool field_valid_ = false;
  DistanceField part_;           // scratch: a re-measured part
  std::vector<std::pair<int, int>> added_cells_;  // scratch: (x, y) of the cells lethal since the last update
  bool need_reinflation_ = true;
};

}  // namespace costmap
}  // namespace fleet_mapping
