#include "fleet_mapping/planning/grid_search.h"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace fleet_mapping {
namespace planning {

int bfs4Steps(const SearchGrid& w, const Eigen::Vector2i& start, const Eigen::Vector2i& goal) {
  const int S = w.stride();
  const std::vector<uint8_t>& c = w.costs();
  std::vector<int32_t> dist(c.size(), -1);
  std::vector<int32_t> queue;
  queue.reserve(dist.size());
  const int s = w.index(start.x(), start.y()), g = w.index(goal.x(), goal.y());
  dist[g] = 0;
  queue.push_back(g);
  const int off[4] = {1, -1, S, -S};
  for (size_t head = 0; head < queue.size(); ++head) {
    const int32_t u = queue[head];
    if (u == s) break;
    for (int o : off) {  // the padded border is blocked
      const int32_t v = u + o;
      if (dist[v] >= 0 || SearchGrid::blocked(c[v])) continue;
      dist[v] = dist[u] + 1;
      queue.push_back(v);
    }
  }
  return dist[s];
}

double dijkstra8Length(const SearchGrid& w, const Eigen::Vector2i& start, const Eigen::Vector2i& goal) {
  const int S = w.stride();
  const std::vector<uint8_t>& c = w.costs();
  std::vector<double> dist(c.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  const int s = w.index(start.x(), start.y()), g = w.index(goal.x(), goal.y());
  dist[g] = 0.0;
  q.push({0.0, g});
  static const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!q.empty()) {
    const auto [d, u] = q.top();
    q.pop();
    if (d > dist[u]) continue;
    if (u == s) return d;
    for (int k = 0; k < 8; ++k) {
      const int32_t v = u + dx[k] + dy[k] * S;
      if (SearchGrid::blocked(c[v])) continue;
      if (k >= 4 && (SearchGrid::blocked(c[u + dx[k]]) || SearchGrid::blocked(c[u + dy[k] * S]))) continue;
      const double nd = d + (k < 4 ? 1.0 : M_SQRT2);
      if (nd < dist[v]) dist[v] = nd, q.push({nd, v});
    }
  }
  return -1.0;
}

}  // namespace planning
}  // namespace fleet_mapping
