#include "fleet_mapping/exploration/wavefront_frontier_detector.h"

#include <deque>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace exploration {
namespace {

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

// The frontier cells joined (8-connected) to seed, marked in done; returns them.
std::vector<int> frontierCluster(const OccupancyGridData& g, int seed, std::vector<uint8_t>& done) {
  std::vector<int> cluster{seed};
  std::deque<int> todo{seed};  // breadth first: consecutive cells lie together, so pieces of the list are pieces of edge
  done[seed] = 2;
  while (!todo.empty()) {
    const int c = todo.front();
    todo.pop_front();
    for (int k = 0; k < 8; ++k) {
      const int x = c % g.width + kDx[k], y = c / g.width + kDy[k];
      if (!g.inside(x, y) || done[y * g.width + x] == 2 || !isFrontierCell(g, x, y)) continue;
      done[y * g.width + x] = 2;
      cluster.push_back(y * g.width + x), todo.push_back(y * g.width + x);
    }
  }
  return cluster;
}

Frontier frontierOf(const OccupancyGridData& g, const std::vector<int>& cluster) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (int c : cluster) mean += Eigen::Vector2d(c % g.width, c / g.width) / static_cast<double>(cluster.size());
  int best = cluster[0];
  for (int c : cluster)
    if ((Eigen::Vector2d(c % g.width, c / g.width) - mean).squaredNorm() <
        (Eigen::Vector2d(best % g.width, best / g.width) - mean).squaredNorm())
      best = c;
  Frontier f;
  f.point = g.centreOf({best % g.width, best / g.width});
  f.cells = static_cast<int>(cluster.size());
  return f;
}

}  // namespace

void WavefrontSettings::validate() const {
  require(min_cells >= 1, "wavefront min_cells", "must be >= 1");
  require(max_cells >= min_cells, "wavefront max_cells", "must be >= min_cells");
}

std::vector<Frontier> detectWavefrontFrontiers(const OccupancyGridData& g, const std::vector<Eigen::Vector2d>& starts,
                                               const WavefrontSettings& s) {
  std::vector<Frontier> out;
  if (g.width <= 0 || g.height <= 0 || g.data.size() != g.cells()) return out;
  std::vector<uint8_t> done(g.cells(), 0);  // 1: reached by the wave, 2: in a frontier already reported
  std::deque<int> wave;
  for (const Eigen::Vector2d& p : starts) {
    const Eigen::Vector2i c = g.cellOf(p);
    if (g.inside(c.x(), c.y()) && !isOccupied(g.at(c.x(), c.y()))) wave.push_back(c.y() * g.width + c.x()), done[wave.back()] = 1;
  }
  while (!wave.empty()) {
    const int c = wave.front();
    wave.pop_front();
    for (int k = 0; k < 4; ++k) {
      const int x = c % g.width + kDx[k], y = c / g.width + kDy[k];
      if (!g.inside(x, y) || done[y * g.width + x] || !isFree(g.at(x, y))) continue;
      if (!isFrontierCell(g, x, y)) {
        done[y * g.width + x] = 1;
        wave.push_back(y * g.width + x);
        continue;
      }
      const std::vector<int> cluster = frontierCluster(g, y * g.width + x, done);
      if (static_cast<int>(cluster.size()) < s.min_cells) continue;
      for (size_t i = 0; i < cluster.size(); i += s.max_cells)  // a long edge: pieces, in the order it was walked
        out.push_back(frontierOf(g, std::vector<int>(cluster.begin() + i,
                                                     cluster.begin() + std::min(cluster.size(), i + s.max_cells))));
      wave.insert(wave.end(), cluster.begin(), cluster.end());  // free cells too: the wave goes on through them
    }
  }
  return out;
}

}  // namespace exploration
}  // namespace fleet_mapping
