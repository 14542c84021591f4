#include "fleet_mapping/merging/transform_graph.h"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>
#include <boost/graph/kruskal_min_spanning_tree.hpp>
#include <deque>
#include <map>

namespace fleet_mapping {
namespace merging {
namespace {

using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                    boost::property<boost::edge_weight_t, double, boost::property<boost::edge_index_t, int>>>;

// Component label of the component to keep.
int chosenComponent(const std::vector<int>& label, size_t preferred_root) {
  std::map<int, size_t> size;
  for (int l : label) ++size[l];
  int best = label.empty() ? -1 : label[std::min(preferred_root, label.size() - 1)];
  for (const auto& [l, n] : size)
    if (n > size[best]) best = l;
  return best;
}

}  // namespace

SpanningTree maximumSpanningTree(size_t grids, const std::vector<PairEdge>& edges, size_t preferred_root) {
  SpanningTree t;
  t.parent.assign(grids, -1), t.via.assign(grids, -1);
  if (grids == 0) return t;
  Graph g(grids);
  for (size_t k = 0; k < edges.size(); ++k)  // Kruskal minimises: negate for the maximum spanning tree
    boost::add_edge(edges[k].i, edges[k].j, {-edges[k].weight, static_cast<int>(k)}, g);
  std::vector<int> label(grids);
  boost::connected_components(g, label.data());
  const int keep = chosenComponent(label, preferred_root);
  t.root = preferred_root < grids && label[preferred_root] == keep
               ? preferred_root : static_cast<size_t>(std::find(label.begin(), label.end(), keep) - label.begin());
  std::vector<Graph::edge_descriptor> tree;
  boost::kruskal_minimum_spanning_tree(g, std::back_inserter(tree));
  std::vector<std::vector<std::pair<size_t, int>>> adjacent(grids);  // neighbour, edge index
  for (const auto& e : tree) {
    const size_t a = boost::source(e, g), b = boost::target(e, g);
    const int k = boost::get(boost::edge_index, g, e);
    adjacent[a].emplace_back(b, k), adjacent[b].emplace_back(a, k);
  }
  std::deque<size_t> queue{t.root};
  std::vector<bool> seen(grids, false);
  seen[t.root] = true;
  while (!queue.empty()) {  // breadth first from the root: each grid after its parent
    const size_t u = queue.front();
    queue.pop_front();
    t.order.push_back(u);
    for (const auto& [v, k] : adjacent[u])
      if (!seen[v]) seen[v] = true, t.parent[v] = static_cast<int>(u), t.via[v] = k, queue.push_back(v);
  }
  return t;
}

}  // namespace merging
}  // namespace fleet_mapping
