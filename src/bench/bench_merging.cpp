// Map merging speed on the real pairs of ../shared/data/maps (no arguments): estimation (feed + estimate,
// cropping included) and composition, medians of 5 runs; the level5 pair is two 4000x4000 canvases, timed
// also without cropping (features on the whole canvas) as the baseline in the same run. Online: ten 2000x2000
// maps (overlapping strips of Willow) estimated from scratch, then again after one of them grew (the node's
// pipeline, kept across rounds), the first as the baseline.
#include <cstdio>
#include <string>

#include "bench_util.h"
#include "fleet_mapping/eval/merge_cases.h"
#include "fleet_mapping/merging/grid_image.h"
#include "fleet_mapping/merging/merging_pipeline.h"

namespace fm = fleet_mapping;
namespace mg = fleet_mapping::merging;
using fm_bench::Clock;
using fm_bench::median;
using fm_bench::msSince;

namespace {

void timePair(const fm::eval::MergeCase& c, std::vector<double>& all_estimates) {
  std::vector<double> est, comp;
  bool merged = false;
  for (int rep = 0; rep < 5; ++rep) {
    mg::MergingPipeline p{mg::MergeSettings{}};
    auto t0 = Clock::now();
    p.feed({c.a, c.b});
    merged = p.estimateTransforms(0);
    est.push_back(msSince(t0));
    t0 = Clock::now();
    const auto out = p.composeGrids();
    comp.push_back(msSince(t0));
  }
  std::string name = c.name;
  for (char& ch : name) ch = (ch == '/' || ch == '-') ? '_' : ch;
  std::printf("%s_%dx%d_estimate_ms: %.1f ms\n", name.c_str(), c.a.width, c.a.height, median(est));
  std::printf("%s_compose_ms: %.1f ms\n", name.c_str(), median(comp));
  std::printf("# %s: %s\n", name.c_str(), merged ? "merged" : "refused");
  all_estimates.push_back(median(est));
}

// The baseline: ORB and the pair estimate on the whole canvases, as m-explore does.
void uncroppedBaseline(const fm::eval::MergeCase& c) {
  std::vector<double> t;
  const mg::MergeSettings s;
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = Clock::now();
    const auto fa = mg::detectFeatures(mg::cellImage(c.a), s), fb = mg::detectFeatures(mg::cellImage(c.b), s);
    mg::estimatePair(fa, fb, s, 3);
    t.push_back(msSince(t0));
  }
  std::printf("%s_uncropped_baseline_estimate_ms: %.1f ms\n", c.name.c_str(), median(t));
}

// Strip k of ten along Willow's known area (each 40 % wide, neighbours overlapping), in a 2000x2000 canvas.
fm::OccupancyGridData willowStrip(const fm::OccupancyGridData& known, int k, double width_share) {
  const int w = static_cast<int>(known.width * width_share), x0 = k * (known.width - known.width * 4 / 10) / 9;
  fm::OccupancyGridData canvas = known;
  canvas.width = canvas.height = 2000;
  canvas.origin -= known.resolution * Eigen::Vector2d(300 + 10 * k, 400 - 10 * k);  // a frame of its own per strip
  canvas.data.assign(static_cast<size_t>(2000) * 2000, -1);
  for (int y = 0; y < known.height; ++y)
    for (int x = x0; x < x0 + w && x < known.width; ++x)
      canvas.data[static_cast<size_t>(y + 400 - 10 * k) * 2000 + x + 300 + 10 * k] = known.at(x, y);
  return canvas;
}

void benchOnline(const std::string& dir) {
  const fm::OccupancyGridData known = mg::cropToKnown(fm::eval::loadImageMap(dir + "willow/navigation_stage_willow-full-0.05.pgm", 0.05), 0);
  std::vector<fm::OccupancyGridData> maps;
  std::vector<std::string> ids;
  for (int k = 0; k < 10; ++k) maps.push_back(willowStrip(known, k, k == 4 ? 0.3 : 0.4)), ids.push_back("robot" + std::to_string(k));
  mg::MergingPipeline p{mg::MergeSettings{}};
  auto t0 = Clock::now();
  p.feed(maps, ids);
  p.estimateTransforms(0);
  const double cold = msSince(t0);
  const size_t merged_cold = p.mergedCount();
  maps[4] = willowStrip(known, 4, 0.4);  // robot4's map grew by 10 % of the building's width
  t0 = Clock::now();
  p.feed(maps, ids);
  p.estimateTransforms(0);
  const double warm = msSince(t0);
  std::printf("ten_maps_2000x2000_estimate_ms: %.1f ms (from scratch, the baseline; %zu merged)\n", cold, merged_cold);
  std::printf("ten_maps_2000x2000_one_grew_estimate_ms: %.1f ms (%zu merged)\n", warm, p.mergedCount());
  std::printf("ten_maps_one_grew_pairs_reused: %zu count (of 45)\n", p.reusedPairs());
  std::printf("ten_maps_one_grew_pairs_kept: %zu count\n", p.keptPairs());
}

}  // namespace

int main() {
  const std::string dir = std::string(FM_SOURCE_DIR) + "/../shared/data/maps/";
  const auto pairs = fm::eval::realPairs(dir);
  if (pairs.empty()) return std::printf("skipped: no maps under %s\n", dir.c_str()), 0;
  std::vector<double> cropped;
  for (const auto& c : pairs) {
    std::vector<double> dummy;
    timePair(c, c.a.width >= 4000 ? dummy : cropped);
    if (c.a.width >= 4000) uncroppedBaseline(c);
  }
  std::printf("cropped_pairs_estimate_ms_median: %.1f ms\n", median(cropped));
  std::printf("cropped_pairs_estimate_ms_max: %.1f ms\n", *std::max_element(cropped.begin(), cropped.end()));
  benchOnline(dir);
  return 0;
}
