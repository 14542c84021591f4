#pragma once
// The match graph: grids are vertices, confident pairs weighted edges. Its largest connected component and
// a maximum spanning tree over it (Boost.Graph), rooted at the grid that gives the global frame.
#include <cstddef>
#include <vector>

namespace fleet_mapping {
namespace merging {

struct PairEdge {
  size_t i = 0, j = 0;
  double weight = 0.0;  // confidence
};

struct SpanningTree {
  size_t root = 0;
  std::vector<int> parent;   // per grid: parent grid, -1 for the root and for grids left out
  std::vector<int> via;      // per grid: index of the edge to its parent, -1 likewise
  std::vector<size_t> order; // grids of the tree, root first, each after its parent
  bool contains(size_t g) const { return g == root || parent[g] >= 0; }
};

// The largest component (ties: the one with preferred_root, else the lowest grid); rooted at preferred_root
// when it is in that component, else at its lowest grid.
SpanningTree maximumSpanningTree(size_t grids, const std::vector<PairEdge>& edges, size_t preferred_root);

}  // namespace merging
}  // namespace fleet_mapping
