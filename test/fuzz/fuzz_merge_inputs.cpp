// libFuzzer target: what the merge tool hands the merging pipeline: two small grids (any cells, resolutions,
// origins) and a known pose (any doubles). Each grid is merged or left out with a reason; the merged grid's
// size matches its cells, and a resolution or known pose that makes no sense must not make a huge grid.
#include <cstdlib>
#include <cstring>

#include "fleet_mapping/merging/merging_pipeline.h"

namespace fm = fleet_mapping;

namespace {

struct Reader {
  const uint8_t* p;
  size_t n;
  template <class T>
  T take() {
    T v{};
    if (n >= sizeof v) std::memcpy(&v, p, sizeof v), p += sizeof v, n -= sizeof v;
    else n = 0;
    return v;
  }
};

fm::OccupancyGridData grid(Reader& r) {
  fm::OccupancyGridData g;
  g.width = 1 + r.take<uint8_t>() % 96, g.height = 1 + r.take<uint8_t>() % 96;
  g.resolution = r.take<uint8_t>() % 4 == 0 ? r.take<double>() : 0.05;
  g.origin = {r.take<float>(), r.take<float>()};
  g.data.resize(g.cells());
  for (auto& c : g.data) {  // each cell from the next byte(s): occupied, free or unknown
    if (r.n == 0) break;
    c = static_cast<int8_t>(r.take<uint8_t>() % 3 == 0 ? 100 : r.take<uint8_t>() % 2 ? 0 : -1);
  }
  return g;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Reader r{data, size};
  const bool known = r.take<uint8_t>() % 2;
  const fm::Pose2D pose{r.take<double>(), r.take<double>(), r.take<double>()};
  std::vector<fm::OccupancyGridData> grids = {grid(r), grid(r)};
  fm::merging::MergingPipeline pipeline{fm::merging::MergeSettings{}};
  pipeline.feed(grids);
  if (known) pipeline.setTransforms({fm::Pose2D{0.0, 0.0, 0.0}, pose});
  else pipeline.estimateTransforms(0);
  if (pipeline.results().size() != grids.size()) std::abort();
  for (const auto& res : pipeline.results())
    if (!res.merged && res.reason.empty()) std::abort();
  const fm::OccupancyGridData merged = pipeline.composeGrids();
  if (merged.data.size() != merged.cells()) std::abort();
  if (merged.cells() > (size_t(1) << 26)) std::abort();  // the composer's cap
  return 0;
}
