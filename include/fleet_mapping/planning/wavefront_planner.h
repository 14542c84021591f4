#pragma once
// The thesis' flood-fill planner, made fast and its paths good: a wavefront from the goal (8-connected, integer
// costs, a bucket queue; ordered by cost + octile distance to the start, weighted by heuristic_weight, when
// goal_directed) over a search grid
// kept from the costmap; the path runs from the start down the wavefront to the goal, then line-of-sight
// shortcuts straighten it. The costmap comes whole or in changed boxes (a costmap topic), or is made here from a
// raw map by the costmap's static and inflation layers; either way only the changed box is translated (and,
// for raw maps, re-inflated) between plans. A start boxed in by obstacles is found by a small flood from it
// before the wavefront floods the rest of the map; the wavefront keeps first to a corridor round the least-cost
// route over blocks of cells (BlockCorridor), the whole map only when that holds no path.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "fleet_mapping/common/occupancy_grid.h"
#include "fleet_mapping/costmap/costmap.h"
#include "fleet_mapping/planning/block_corridor.h"
#include "fleet_mapping/planning/map_inflater.h"
#include "fleet_mapping/planning/plan.h"
#include "fleet_mapping/planning/planner_settings.h"
#include "fleet_mapping/planning/search_grid.h"

namespace fleet_mapping {
namespace planning {

class WavefrontPlanner {
 public:
  explicit WavefrontPlanner(const PlannerSettings& s);

  // A costmap (costmap_2d values) to plan on, copied.
  void setCostmap(const costmap::Costmap& c);
  // Cells of box changed in c, which has the geometry given to setCostmap.
  void updateCostmap(const costmap::Costmap& c, const costmap::CellBox& box);
  // A patch of a published costmap (OccupancyGrid values, costmap_2d's translation); false (why) if it does not fit.
  bool updateCostmap(const costmap::GridPatch& patch, std::string& why);
  // A raw map (0..100, -1), inflated here; patches of it re-inflate their box only.
  void setMap(const OccupancyGridData& grid);
  bool updateMap(const costmap::GridPatch& patch, std::string& why);

  // start and goal in metres, map frame.
  Plan plan(const Eigen::Vector2d& start, const Eigen::Vector2d& goal);
  Plan plan(const OccupancyGridData& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal);  // setMap + plan

  bool hasMap() const { return source_ != nullptr && source_->width() > 0 && source_->height() > 0; }
  const costmap::Costmap& costmap() const { return *source_; }  // requires hasMap()
  const SearchGrid& searchGrid() const { return grid_; }
  const PlannerSettings& settings() const { return s_; }

 private:
  // One flood fill from the goal; true when it reached the start. Fills plan.cells (start -> goal).
  bool search(const Eigen::Vector2i& start, const Eigen::Vector2i& goal, Plan& plan);
  // True when the free cells 4-connected to from run out within limit cells without meeting other.
  bool boxedIn(const Eigen::Vector2i& from, const Eigen::Vector2i& other, size_t limit, Plan& plan);
  void nextGeneration();
  void updateGrid(const costmap::CellBox& box);  // box of the source changed: the search grid and the corridor follow
  void rebuildGrid();
  int corridorCells() const;

  PlannerSettings s_;
  std::unique_ptr<MapInflater> inflater_;  // raw maps
  costmap::Costmap own_;                   // costmaps given to setCostmap
  const costmap::Costmap* source_ = nullptr;
  SearchGrid grid_;
  BlockCorridor corridor_;  // where a search may go, and "no path" before any search
  struct Node {
    int32_t g, parent;
    uint32_t stamp;  // g and parent are this search's where stamp == generation_
  };
  struct Entry {
    int32_t x, y, g;  // the cell (its index is a multiply-add away; the heuristic needs x, y), g when queued
  };
  std::vector<Node> nodes_;
  uint32_t generation_ = 0;
  std::vector<std::vector<Entry>> buckets_;
  std::vector<int32_t> queue_;
};

// Greedy line-of-sight shortcuts over cells the grid does not block; keeps the ends.
std::vector<Eigen::Vector2i> shortcut(const std::vector<Eigen::Vector2i>& cells, const SearchGrid& w);
bool lineOfSight(const Eigen::Vector2i& a, const Eigen::Vector2i& b, const SearchGrid& w);

}  // namespace planning
}  // namespace fleet_mapping
