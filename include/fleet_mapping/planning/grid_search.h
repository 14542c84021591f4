#pragma once
// Reference searches the planners are measured against: a plain 4-connected BFS (the speed floor) and an
// exact 8-connected Dijkstra over the same blocked cells (the optimal length). Whole grid, no windows.
#include <Eigen/Core>
#include <vector>

#include "fleet_mapping/planning/search_grid.h"

namespace fleet_mapping {
namespace planning {

// Steps of the shortest 4-connected path between free cells (-1 when none); free = cost not blocked.
int bfs4Steps(const SearchGrid& w, const Eigen::Vector2i& start, const Eigen::Vector2i& goal);
// Length in cells of the shortest 8-connected path (no corner cutting), -1 when none.
double dijkstra8Length(const SearchGrid& w, const Eigen::Vector2i& start, const Eigen::Vector2i& goal);

}  // namespace planning
}  // namespace fleet_mapping
