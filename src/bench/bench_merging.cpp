// Map merging speed on the real pairs of ../shared/data/maps (no arguments): estimation (feed + estimate,
// cropping included) and composition, medians of 5 runs; the level5 pair is two 4000x4000 canvases, timed
// also without cropping (features on the whole canvas) as the baseline in the same run.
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
  return 0;
}
