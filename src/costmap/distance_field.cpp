#include "fleet_mapping/costmap/distance_field.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace fleet_mapping {
namespace costmap {
namespace {

constexpr int32_t kFar = DistanceField::kFar;

// Where the parabolas of columns p < q cross, as a fraction num / den (den > 0), from g = f + q^2: integers,
// no division (g fits 32 bits: f is capped at 2^28 and rows are at most 2^15 wide).
struct Cross {
  int32_t num, den;
};
inline bool notBefore(const Cross& a, const Cross& b) {  // a <= b
  return int64_t(a.num) * b.den <= int64_t(b.num) * a.den;
}

// Squared distance along one row, for q0 <= q < q1 only: d[q] = min_p (q - p)^2 + f[p] over the row's finite f
// (the lower envelope of the parabolas); g is scratch of n.
void envelope(const int32_t* f, int32_t* d, int n, int q0, int q1, std::vector<int>& v, std::vector<Cross>& z,
              std::vector<int32_t>& g) {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] >= kFar) continue;
    g[q] = f[q] + q * q;
    Cross s{0, 1};
    while (k >= 0) {
      s = {g[q] - g[v[k]], 2 * (q - v[k])};
      if (k == 0 || !notBefore(s, z[k])) break;  // z[0] is minus infinity
      --k;
    }
    ++k;
    v[k] = q, z[k] = s;
  }
  if (k < 0) return (void)std::fill(d + q0, d + q1, kFar);
  int j = 0;
  for (int q = q0; q < q1; ++q) {
    while (j < k && z[j + 1].num < int64_t(q) * z[j + 1].den) ++j;  // z[j + 1] < q
    const int32_t dx = q - v[j];
    d[q] = dx * dx + f[v[j]];
  }
}

// The same within a radius r, in 16 bits: d[q] = min over |dx| <= r of dx^2 + f[q + dx], one shifted pass per
// dx (8 lanes per SSE2 instruction; for small radii this beats the envelope). Results above r^2 mean "farther".
#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target_clones("avx2", "default")))  // 16 lanes where the CPU has them, chosen at load time
#endif
void bounded(const int16_t* f, int16_t* d, int n, int q0, int q1, int r) {
  std::copy(f + q0, f + q1, d + q0);
  for (int dx = 1; dx <= r; ++dx) {
    const int16_t dx2 = static_cast<int16_t>(dx * dx);
    for (int q = q0; q < std::min(q1, n - dx); ++q) d[q] = std::min<int16_t>(d[q], static_cast<int16_t>(f[q + dx] + dx2));
    for (int q = std::max(q0, dx); q < q1; ++q) d[q] = std::min<int16_t>(d[q], static_cast<int16_t>(f[q - dx] + dx2));
  }
}

// The only cost in the set, or -1 when it holds none or several.
int singleCost(const CostSet& sources) {
  int found = -1;
  for (int v = 0; v < 256; ++v)
    if (sources[v]) {
      if (found >= 0) return -1;
      found = v;
    }
  return found;
}

// Cells of the box g to the nearest source in the same column of g (runs down, then up), capped at cap
// (at most 2^14 + 1: 16 bits hold it, and twice as many lanes vectorise).
// The result lives in a buffer kept per thread: a fresh one costs more in page faults than the passes.
const std::vector<int16_t>& columns(const Costmap& c, const CellBox& g, const CostSet& sources, int16_t cap) {
  const int w = g.width(), h = g.height();
  thread_local std::vector<int16_t> col;
  col.resize(static_cast<size_t>(w) * h);
  std::vector<int16_t> keep(static_cast<size_t>(w));  // per cell of the row: 0 at a source, all ones elsewhere
  const int single = singleCost(sources);
  for (int y = 0; y < h; ++y) {
    const uint8_t* __restrict in = &c.costs()[c.index(g.x0, g.y0 + y)];
    int16_t* __restrict kp = keep.data();
    if (single >= 0)  // one source cost (inflation's lethal): a compare, which vectorises; a lookup does not
      for (int i = 0; i < w; ++i) kp[i] = in[i] == single ? 0 : -1;
    else
      for (int i = 0; i < w; ++i) kp[i] = sources[in[i]] ? 0 : -1;
    int16_t* __restrict out = &col[static_cast<size_t>(y) * w];
    const int16_t* __restrict prev = y > 0 ? out - w : nullptr;
    const int16_t* __restrict k = keep.data();
    if (!prev)  // branch-free bodies, so that they vectorise
      for (int i = 0; i < w; ++i) out[i] = static_cast<int16_t>(cap & k[i]);
    else
      for (int i = 0; i < w; ++i) out[i] = static_cast<int16_t>(std::min<int16_t>(cap, int16_t(prev[i] + 1)) & k[i]);
  }
  for (int y = h - 2; y >= 0; --y) {
    int16_t* __restrict out = &col[static_cast<size_t>(y) * w];
    const int16_t* __restrict next = out + w;
    for (int i = 0; i < w; ++i) out[i] = std::min<int16_t>(out[i], int16_t(next[i] + 1));
  }
  return col;
}

// Within a small radius r: rows in 16 bits too (see bounded()); g holds f.box and the sources seen.
void boundedField(const Costmap& c, const CellBox& g, const CostSet& sources, int r, DistanceField& f) {
  const std::vector<int16_t>& col = columns(c, g, sources, static_cast<int16_t>(r + 1));
  const int w = g.width(), q0 = f.box.x0 - g.x0, q1 = f.box.x1 - g.x0, r2 = r * r;
  std::vector<int16_t> sq(static_cast<size_t>(w)), row(static_cast<size_t>(w));
  for (int y = f.box.y0; y < f.box.y1; ++y) {
    const int16_t* in = &col[static_cast<size_t>(y - g.y0) * w];
    for (int q = 0; q < w; ++q) sq[q] = static_cast<int16_t>(in[q] * in[q]);
    bounded(sq.data(), row.data(), w, q0, q1, r);
    int32_t* out = &f.d2[static_cast<size_t>(y - f.box.y0) * f.box.width()];
    for (int q = q0; q < q1; ++q) out[q - q0] = row[q] <= r2 ? row[q] : kFar;
  }
}

// Any radius: rows by the lower envelope, in 32 bits.
void exactField(const Costmap& c, const CellBox& g, const CostSet& sources, int max_cells, DistanceField& f) {
  const std::vector<int16_t>& col = columns(c, g, sources, static_cast<int16_t>(max_cells + 1));
  const int w = g.width(), q0 = f.box.x0 - g.x0, q1 = f.box.x1 - g.x0;
  std::vector<int32_t> sq(static_cast<size_t>(w)), row(static_cast<size_t>(w));
  std::vector<int> v(static_cast<size_t>(w));
  std::vector<Cross> z(static_cast<size_t>(w) + 1);
  std::vector<int32_t> scratch(static_cast<size_t>(w));
  for (int y = f.box.y0; y < f.box.y1; ++y) {
    // A column farther than max_cells from its sources cannot bring any cell within max_cells: left out.
    const int16_t* in = &col[static_cast<size_t>(y - g.y0) * w];
    for (int q = 0; q < w; ++q) sq[q] = in[q] <= max_cells ? int32_t(in[q]) * in[q] : kFar;
    envelope(sq.data(), row.data(), w, q0, q1, v, z, scratch);
    std::copy(row.begin() + q0, row.begin() + q1, &f.d2[static_cast<size_t>(y - f.box.y0) * f.box.width()]);
  }
}

// Radii up to this use boundedField(): its cost grows with the radius, the envelope's does not (measured by
// bench_costmap: at 66 cells the envelope was 3x faster, at 13 cells the bounded passes win).
constexpr int kBoundedUpTo = 20;

}  // namespace

CostSet costSet(std::initializer_list<uint8_t> costs) {
  CostSet s{};
  for (uint8_t c : costs) s[c] = true;
  return s;
}

void distanceField(const Costmap& c, const CellBox& box, const CostSet& sources, int max_cells, int margin,
                   DistanceField& f) {
  f.box = box.clipped(c.width(), c.height());
  f.d2.resize(static_cast<size_t>(f.box.width()) * f.box.height());
  if (f.box.empty()) return;
  const CellBox g = f.box.grown(margin).clipped(c.width(), c.height());
  if (g.width() > kMaxFieldWidth) throw std::invalid_argument("distanceField: rows wider than 32768 cells");
  if (max_cells <= kBoundedUpTo) boundedField(c, g, sources, max_cells, f);
  else exactField(c, g, sources, std::min(max_cells, 1 << 14), f);
}

DistanceField distanceField(const Costmap& c, const CellBox& box, const CostSet& sources, int max_cells, int margin) {
  DistanceField f;
  distanceField(c, box, sources, max_cells, margin, f);
  return f;
}

namespace {

// out[q] = min(out[q], (squared distance from q to columns [a, b]) + f) for q in [lo, hi): a run of source
// columns with one vertical distance, over part of a row.
#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target_clones("avx2", "default")))
#endif
void stamp(int32_t* out, int lo, int hi, int a, int b, int32_t f) {
  for (int q = lo; q < std::min(hi, a); ++q) out[q] = std::min(out[q], (a - q) * (a - q) + f);
  for (int q = std::max(lo, a); q < std::min(hi, b + 1); ++q) out[q] = std::min(out[q], f);
  for (int q = std::max(lo, b + 1); q < hi; ++q) out[q] = std::min(out[q], (q - b) * (q - b) + f);
}

}  // namespace

void sparseDistanceField(std::vector<std::pair<int, int>> sources, const CellBox& box, int max_cells, DistanceField& f) {
  f.box = box;
  f.d2.assign(static_cast<size_t>(box.width()) * box.height(), kFar);
  if (box.empty() || sources.empty()) return;
  std::sort(sources.begin(), sources.end());  // by column, then row
  struct Column {
    int x;
    size_t at, end;  // its sources' range in `sources`; at: the nearest at or above the current row
  };
  std::vector<Column> columns;
  for (size_t i = 0; i < sources.size(); ++i) {
    if (sources[i].first < box.x0 - max_cells || sources[i].first >= box.x1 + max_cells) continue;
    if (columns.empty() || columns.back().x != sources[i].first) columns.push_back({sources[i].first, i, i});
    columns.back().end = i + 1;
  }
  const int64_t r2 = int64_t(max_cells) * max_cells;
  auto stampRun = [&](int32_t* out, int a, int b, int dy) {
    const int span = static_cast<int>(std::sqrt(static_cast<double>(r2 - int64_t(dy) * dy)));  // within max_cells
    stamp(out, std::max(box.x0, a - span), std::min(box.x1, b + span + 1), a, b, dy * dy);
  };
  for (int y = box.y0; y < box.y1; ++y) {
    int32_t* out = &f.d2[static_cast<size_t>(y - box.y0) * box.width()] - box.x0;  // indexed by x
    int run_a = 0, run_b = -2, run_dy = -1;  // adjacent columns at one distance are stamped as one run
    for (Column& c : columns) {  // the column's nearest source: its pointer only moves down the column
      while (c.at + 1 < c.end && sources[c.at + 1].second <= y) ++c.at;
      int dy = std::abs(sources[c.at].second - y);
      if (c.at + 1 < c.end) dy = std::min(dy, sources[c.at + 1].second - y);
      if (dy > max_cells) continue;
      if (dy == run_dy && c.x == run_b + 1) {
        run_b = c.x;
        continue;
      }
      if (run_dy >= 0) stampRun(out, run_a, run_b, run_dy);
      run_a = run_b = c.x, run_dy = dy;
    }
    if (run_dy >= 0) stampRun(out, run_a, run_b, run_dy);
  }
}

bool anyCost(const Costmap& c, const CellBox& box, const CostSet& costs) {
  const CellBox b = box.clipped(c.width(), c.height());
  for (int y = b.y0; y < b.y1; ++y) {
    const uint8_t* in = &c.costs()[c.index(b.x0, y)];
    for (int i = 0; i < b.width(); ++i)
      if (costs[in[i]]) return true;
  }
  return false;
}

}  // namespace costmap
}  // namespace fleet_mapping
