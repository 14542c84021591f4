#pragma once
// Obstacles the infrastructure cameras placed, each a footprint polygon in the map frame, written lethal. When one
// moves, the update covers its previous and its new footprint only: the master is reset there and the layers
// below write what the map has (so a wall under the old place stays), then this layer its obstacles.
#include <map>
#include <string>

#include "fleet_mapping/costmap/footprint.h"
#include "fleet_mapping/costmap/layer.h"

namespace fleet_mapping {
namespace costmap {

class CameraObstacleLayer : public Layer {
 public:
  void setObstacle(const std::string& id, const Polygon& footprint);  // new, or moved there
  void removeObstacle(const std::string& id);
  size_t size() const { return obstacles_.size(); }

  void updateBounds(double robot_x, double robot_y, double robot_yaw, Bounds& bounds) override;
  void updateCosts(Costmap& master, const CellBox& box) override;
  void reset() override;
  void matchSize() override { pending_.include(allFootprints()); }

 private:
  Bounds allFootprints() const;
  std::map<std::string, Polygon> obstacles_;
  Bounds pending_;  // the footprints changed since the last update
};

// Cells of c whose centres lie inside polygon (map frame), within box, set to value.
void fillPolygon(Costmap& c, const Polygon& polygon, const CellBox& box, uint8_t value);

}  // namespace costmap
}  // namespace fleet_mapping
