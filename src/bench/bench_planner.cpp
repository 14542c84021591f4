// Planner figures, one per line, each against a plain 4-connected BFS over the same cells in the same run (the
// speed floor) and an exact 8-connected Dijkstra (the optimal length), on the Willow Garage map
// (../shared/data, 1165x945 at 0.05 m) and on a 1000x1000 grid of rooms (10 m at 1 cm):
// - a plan right after a 1 m x 1 m map update (the live case: the mapper publishes a changed tile, the static
//   and inflation layers re-inflate its box, the search grid takes it), on a brand-new map (whole inflation),
//   and on the same map again, for five far-apart pairs;
// - the 10 farthest pairs (by path length) after an update, each over its own floor, at p90;
// - unreachable goals (goal sealed off, start boxed in) after an update, over the far pairs' floor;
// - path length over the optimum; OMPL's RRTConnect and RRT* for comparison; a 2 m plan at 1 cm.
// Every time is the fastest of 7 repetitions (this VM's neighbours make single runs vary by 2x), plans and
// their floors measured alternately.
#include <algorithm>
#include <cstdio>
#include <opencv2/core/utility.hpp>
#include <random>

#include "bench_maps.h"
#include "bench_util.h"
#include "fleet_mapping/planning/grid_search.h"
#include "fleet_mapping/planning/map_inflater.h"
#include "fleet_mapping/planning/ompl_planner.h"
#include "fleet_mapping/planning/wavefront_planner.h"

namespace fm = fleet_mapping;
namespace fp = fleet_mapping::planning;
namespace fc = fleet_mapping::costmap;
using fm_bench::Clock;
using fm_bench::fastest;
using fm_bench::Updates;
using fm_bench::median;
using fm_bench::msSince;

constexpr int kReps = 7;

namespace {

using Pair = std::pair<Eigen::Vector2i, Eigen::Vector2i>;

// 10 m x 10 m at 1 cm: a 4 x 4 block of 2.5 m rooms, 5 cm walls, a 1 m door in the middle of each wall.
fm::OccupancyGridData rooms() {
  fm::OccupancyGridData g;
  g.width = g.height = 1000, g.resolution = 0.01;
  g.data.assign(1000000, 0);
  auto wall = [&](int x, int y) { g.data[static_cast<size_t>(y) * 1000 + x] = 100; };
  for (int k = 0; k <= 4; ++k) {
    const int at = std::min(999, k * 250);
    for (int t = 0; t < 1000; ++t) {
      const bool door = (t % 250) > 75 && (t % 250) < 175 && k > 0 && k < 4;
      for (int d = 0; d < 5; ++d) {
        const int a = std::min(999, std::max(0, at + d - 2));
        if (!door) wall(a, t), wall(t, a);
      }
    }
  }
  return g;
}

// The nearest cell to (cx, cy) with no surcharge at all: well clear of walls.
Eigen::Vector2i clearNear(const fp::SearchGrid& w, int cx, int cy) {
  for (int r = 0; r < std::max(w.width(), w.height()); ++r)
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if (w.contains(cx + dx, cy + dy) && w.cost(cx + dx, cy + dy) == 0) return {cx + dx, cy + dy};
  return {cx, cy};
}

std::vector<Pair> farApartPairs(const fp::SearchGrid& w) {
  const double f[5][4] = {{0.1, 0.1, 0.9, 0.9}, {0.9, 0.1, 0.1, 0.9}, {0.1, 0.5, 0.9, 0.5},
                          {0.5, 0.1, 0.5, 0.9}, {0.2, 0.8, 0.85, 0.2}};
  std::vector<Pair> out;
  auto at = [&](double fx, double fy) { return clearNear(w, int(fx * w.width()), int(fy * w.height())); };
  for (const auto& p : f) out.emplace_back(at(p[0], p[1]), at(p[2], p[3]));
  return out;
}

// The 10 pairs of a 6 x 6 lattice of clear cells with the longest 4-connected paths between them.
std::vector<Pair> farthestPairs(const fp::SearchGrid& w) {
  std::vector<Eigen::Vector2i> cells;
  for (int i = 1; i <= 6; ++i)
    for (int j = 1; j <= 6; ++j) cells.push_back(clearNear(w, i * w.width() / 7, j * w.height() / 7));
  std::vector<std::pair<int, Pair>> all;
  for (size_t i = 0; i < cells.size(); ++i)
    for (size_t j = i + 1; j < cells.size(); ++j) {
      const int steps = fp::bfs4Steps(w, cells[i], cells[j]);
      if (steps > 0) all.push_back({steps, {cells[i], cells[j]}});
    }
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<Pair> out;
  for (size_t k = 0; k < all.size() && out.size() < 10; ++k) {
    const bool seen = std::any_of(out.begin(), out.end(), [&](const Pair& p) { return p == all[k].second; });
    if (!seen) out.push_back(all[k].second);
  }
  return out;
}

// A finished building map: unseen space beyond its walls is no reason to detour (the live default is).
fp::PlannerSettings staticMapSettings() {
  fp::PlannerSettings s;
  s.unknown_cost = 0;
  return s;
}

// ms to update the map by a 1 m patch and plan (median of reps), the patch undone after each.
double planAfterUpdateMs(fp::WavefrontPlanner& p, Updates& u, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                         fp::Plan* out = nullptr, int reps = kReps) {
  std::vector<double> t;
  std::string why;
  for (int rep = 0; rep < reps; ++rep) {
    const fc::GridPatch patch = u.next();
    const auto t0 = Clock::now();
    p.updateMap(patch, why);
    const fp::Plan plan = p.plan(a, b);
    t.push_back(msSince(t0));
    if (out) *out = plan;
    p.updateMap(u.restore(patch), why);
  }
  return fastest(t);
}

double bfsMs(const fp::SearchGrid& w, const Pair& pr, int reps = kReps) {
  std::vector<double> t;
  for (int rep = 0; rep < reps; ++rep) {
    const auto t0 = Clock::now();
    fp::bfs4Steps(w, pr.first, pr.second);
    t.push_back(msSince(t0));
  }
  return fastest(t);
}

// A ring of obstacles round cell c, radius m cells: whatever is inside is cut off.
fm::OccupancyGridData sealed(fm::OccupancyGridData g, const Eigen::Vector2i& c, int m) {
  for (int k = -m; k <= m; ++k)
    for (const Eigen::Vector2i& q : {Eigen::Vector2i(c.x() + k, c.y() - m), Eigen::Vector2i(c.x() + k, c.y() + m),
                                     Eigen::Vector2i(c.x() - m, c.y() + k), Eigen::Vector2i(c.x() + m, c.y() + k)})
      if (g.inside(q.x(), q.y())) g.data[static_cast<size_t>(q.y()) * g.width + q.x()] = 100;
  return g;
}

void benchOmpl(const char* name, const fm::OccupancyGridData& grid, const std::vector<Pair>& pairs,
               const std::vector<double>& optimal) {
  fp::PlannerSettings connect_s = staticMapSettings(), star_s = connect_s;
  connect_s.backend = "ompl_rrtconnect", star_s.backend = "ompl_rrtstar";
  const fp::OmplPlanner connect(connect_s), star(star_s);
  std::vector<double> ms, connect_ratio, star_ratio;
  for (size_t i = 0; i < pairs.size(); ++i) {
    const auto t0 = Clock::now();
    const fp::Plan rc = connect.plan(grid, grid.centreOf(pairs[i].first), grid.centreOf(pairs[i].second));
    ms.push_back(msSince(t0));
    const fp::Plan rs = star.plan(grid, grid.centreOf(pairs[i].first), grid.centreOf(pairs[i].second));
    if (rc.ok()) connect_ratio.push_back(rc.length / optimal[i]);
    if (rs.ok()) star_ratio.push_back(rs.length / optimal[i]);
  }
  std::printf("%s_ompl_rrtconnect_ms_median: %.1f ms\n", name, median(ms));
  if (!connect_ratio.empty())
    std::printf("%s_ompl_rrtconnect_length_over_optimal_median: %.3f ratio\n", name, median(connect_ratio));
  std::printf("%s_ompl_rrtstar_solved: %zu of %zu count\n", name, star_ratio.size(), pairs.size());
  if (!star_ratio.empty())
    std::printf("%s_ompl_rrtstar_1s_length_over_optimal_median: %.3f ratio\n", name, median(star_ratio));
}

void bench(const char* name, const fm::OccupancyGridData& grid, bool full) {
  const fp::PlannerSettings s = staticMapSettings();
  fp::MapInflater inflater(s);
  inflater.setMap(grid);
  fp::SearchGrid whole;
  whole.rebuild(inflater.costmap(), s);
  fp::WavefrontPlanner planner(s), live{fp::PlannerSettings{}};
  Updates updates(grid);
  std::vector<double> fresh, after, same, floor, ratio, live_ratio, optimal;
  std::vector<Pair> pairs;
  for (const Pair& pr : farApartPairs(whole)) {
    const Eigen::Vector2d a = grid.centreOf(pr.first), b = grid.centreOf(pr.second);
    std::vector<double> t_new, t_same;
    fp::Plan plan;
    for (int rep = 0; rep < kReps; ++rep) {
      auto t0 = Clock::now();
      plan = planner.plan(grid, a, b);  // a brand-new map: inflated whole
      t_new.push_back(msSince(t0));
      t0 = Clock::now();
      plan = planner.plan(a, b);  // the same map again
      t_same.push_back(msSince(t0));
    }
    const double opt = fp::dijkstra8Length(whole, pr.first, pr.second) * grid.resolution;
    if (!plan.ok() || opt <= 0.0) {
      std::printf("# %s: pair skipped: %s\n", name, plan.message.c_str());
      continue;
    }
    fp::Plan updated;
    after.push_back(planAfterUpdateMs(planner, updates, a, b, &updated));
    fresh.push_back(fastest(t_new)), same.push_back(fastest(t_same)), floor.push_back(bfsMs(whole, pr));
    ratio.push_back(plan.length / opt), optimal.push_back(opt), pairs.push_back(pr);
    const fp::Plan lp = live.plan(grid, a, b);
    if (lp.ok()) live_ratio.push_back(lp.length / opt);
    std::printf("# %s pair %zu: %.1f m, %.2f ms after update (%s), %.2f ms new map, %.2f ms same map, bfs floor "
                "%.2f ms, length / optimal %.3f, %zu cells expanded\n", name, pairs.size(), plan.length, after.back(),
                updated.message.c_str(), fresh.back(), same.back(), floor.back(), ratio.back(), plan.expanded);
  }
  if (pairs.empty()) return;
  const double fl = median(floor);
  std::printf("%s_bfs4_floor_ms_median: %.2f ms\n", name, fl);
  std::printf("%s_plan_after_update_ms_median: %.2f ms\n", name, median(after));
  std::printf("%s_plan_after_update_over_bfs_floor: %.2f x\n", name, median(after) / fl);
  std::printf("%s_plan_new_map_over_bfs_floor: %.2f x\n", name, median(fresh) / fl);
  std::printf("%s_plan_same_map_over_bfs_floor: %.2f x\n", name, median(same) / fl);
  std::printf("%s_length_over_optimal_max: %.3f ratio\n", name, *std::max_element(ratio.begin(), ratio.end()));
  std::printf("%s_length_over_optimal_median: %.3f ratio\n", name, median(ratio));
  if (!live_ratio.empty())
    std::printf("%s_live_defaults_length_over_optimal_max: %.3f ratio\n", name,
                *std::max_element(live_ratio.begin(), live_ratio.end()));
  if (!full) return;
  // The 10 farthest pairs, each after an update, over its own floor.
  planner.setMap(grid);
  std::vector<double> far_ratio;
  for (const Pair& pr : farthestPairs(whole)) {
    fp::Plan plan;
    const double ms = planAfterUpdateMs(planner, updates, grid.centreOf(pr.first), grid.centreOf(pr.second), &plan);
    if (plan.ok()) far_ratio.push_back(ms / bfsMs(whole, pr));
    else std::printf("# %s far pair: %s\n", name, plan.message.c_str());
  }
  std::printf("%s_far_pairs: %zu count\n", name, far_ratio.size());
  std::printf("%s_far_p90_over_bfs_floor: %.2f x\n", name, fm_bench::percentile(far_ratio, 0.9));
  // Unreachable: the goal sealed off, then the start boxed in (1 m rings), each after an update.
  double worst = 0.0;
  for (bool seal_goal : {true, false}) {
    const Pair& pr = pairs.front();
    fp::WavefrontPlanner p(s);
    p.setMap(sealed(grid, seal_goal ? pr.second : pr.first, static_cast<int>(1.0 / grid.resolution)));
    fp::Plan plan;
    const double ms = planAfterUpdateMs(p, updates, grid.centreOf(pr.first), grid.centreOf(pr.second), &plan);
    std::printf("# %s unreachable (%s): %s, %.2f ms, %zu cells expanded\n", name, seal_goal ? "goal sealed" : "start boxed in",
                plan.message.c_str(), ms, plan.expanded);
    if (plan.ok()) std::printf("# %s: the sealed pair was reachable: the bench is wrong\n", name);
    worst = std::max(worst, ms);
  }
  std::printf("%s_unreachable_over_bfs_floor: %.2f x\n", name, worst / fl);
  benchOmpl(name, grid, pairs, optimal);
}

void benchShort(const fm::OccupancyGridData& grid) {
  fp::WavefrontPlanner planner(staticMapSettings());
  Updates updates(grid);
  std::vector<double> t, t_warm;
  fp::Plan plan;
  for (int rep = 0; rep < 50; ++rep) {
    auto t0 = Clock::now();
    plan = planner.plan(grid, {3.0, 3.3}, {4.7, 4.4});  // 2.0 m apart, inside one room
    t.push_back(msSince(t0));
    t0 = Clock::now();
    plan = planner.plan({3.0, 3.3}, {4.7, 4.4});
    t_warm.push_back(msSince(t0));
  }
  std::printf("short_2m_plan_new_map_ms_median: %.3f ms\n", median(t));
  std::printf("short_2m_plan_same_map_ms_median: %.3f ms\n", median(t_warm));
  std::printf("short_2m_plan_after_update_ms_median: %.3f ms\n",
              planAfterUpdateMs(planner, updates, {3.0, 3.3}, {4.7, 4.4}, &plan, 50));
  std::printf("short_2m_plan_status: %s\n", plan.message.c_str());
}

}  // namespace

int main() {
  cv::setNumThreads(1);  // one core, like the BFS floor
  const auto willow = fm_bench::loadWillow();
  if (!willow) std::printf("willow: skipped (no ../shared/data)\n");
  else bench("willow", *willow, true);
  const fm::OccupancyGridData r = rooms();
  bench("rooms_1cm", r, false);
  benchShort(r);
  return 0;
}
