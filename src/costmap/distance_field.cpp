#include "fleet_mapping/costmap/distance_field.h"

#include <algorithm>
#include <cmath>

namespace fleet_mapping {
namespace costmap {
namespace {

constexpr int32_t kFar = DistanceField::kFar;

// Where the parabolas of columns p < q cross, as a fraction num / den (den > 0): integers, no division.
struct Cross {
  int64_t num, den;
};
inline Cross cross(const int32_t* f, int p, int q) {
  return {(static_cast<int64_t>(f[q]) + int64_t(q) * q) - (static_cast<int64_t>(f[p]) + int64_t(p) * p), 2 * int64_t(q - p)};
}
inline bool notBefore(const Cross& a, const Cross& b) { return a.num * b.den <= b.num * a.den; }  // a <= b

// Squared distance along one row: d[q] = min_p (q - p)^2 + f[p] over the row's finite f (lower envelope).
void envelope(const int32_t* f, int32_t* d, int n, std::vector<int>& v, std::vector<Cross>& z) {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] >= kFar) continue;
    Cross s{0, 1};
    while (k >= 0) {
      s = cross(f, v[k], q);
      if (k == 0 || !notBefore(s, z[k])) break;  // z[0] is minus infinity
      --k;
    }
    ++k;
    v[k] = q, z[k] = s;
  }
  if (k < 0) {
    std::fill_n(d, n, kFar);
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (j < k && z[j + 1].num < int64_t(q) * z[j + 1].den) ++j;  // z[j + 1] < q
    const int64_t dx = q - v[j], d2 = dx * dx + f[v[j]];
    d[q] = static_cast<int32_t>(std::min<int64_t>(d2, kFar));
  }
}

// The same within a radius r, in 16 bits: columns come capped at (r + 1)^2, and d[q] = min over |dx| <= r of
// dx^2 + f[q + dx], one shifted pass per dx (8 lanes per SSE2 instruction; for inflation's small radii this
// beats the envelope by far). Results above r^2 mean "farther than r".
void bounded(const int16_t* f, int16_t* d, int n, int r) {
  std::copy_n(f, n, d);
  for (int dx = 1; dx <= r && dx < n; ++dx) {
    const int16_t dx2 = static_cast<int16_t>(dx * dx);
    for (int q = 0; q + dx < n; ++q) d[q] = std::min<int16_t>(d[q], static_cast<int16_t>(f[q + dx] + dx2));
    for (int q = dx; q < n; ++q) d[q] = std::min<int16_t>(d[q], static_cast<int16_t>(f[q - dx] + dx2));
  }
}

// Within a small radius: columns and rows in 16 bits (see bounded()).
void boundedField(const Costmap& c, const CostSet& sources, int r, DistanceField& f) {
  const int w = f.box.width(), h = f.box.height();
  const int16_t cap = static_cast<int16_t>(r + 1);
  std::vector<int16_t> col(static_cast<size_t>(w) * h), row(static_cast<size_t>(w));
  for (int y = 0; y < h; ++y) {  // cells to the nearest source above, then below, capped at r + 1
    const uint8_t* in = &c.costs()[c.index(f.box.x0, f.box.y0 + y)];
    int16_t* out = &col[static_cast<size_t>(y) * w];
    const int16_t* prev = y > 0 ? out - w : nullptr;
    for (int i = 0; i < w; ++i)
      out[i] = sources[in[i]] ? 0 : prev ? std::min<int16_t>(cap, static_cast<int16_t>(prev[i] + 1)) : cap;
  }
  for (int y = h - 2; y >= 0; --y) {
    int16_t* out = &col[static_cast<size_t>(y) * w];
    const int16_t* next = out + w;
    for (int i = 0; i < w; ++i) out[i] = std::min<int16_t>(out[i], static_cast<int16_t>(next[i] + 1));
  }
  for (int16_t& v : col) v = static_cast<int16_t>(v * v);
  const int32_t r2 = r * r;
  f.d2.resize(col.size());
  for (int y = 0; y < h; ++y) {
    bounded(&col[static_cast<size_t>(y) * w], row.data(), w, r);
    int32_t* out = &f.d2[static_cast<size_t>(y) * w];
    for (int i = 0; i < w; ++i) out[i] = row[i] <= r2 ? row[i] : kFar;
  }
}

constexpr int kBoundedUpTo = 100;  // cells: radii up to this use boundedField() ((r + 1)^2 + r^2 fits 16 bits)

}  // namespace

CostSet costSet(std::initializer_list<uint8_t> costs) {
  CostSet s{};
  for (uint8_t c : costs) s[c] = true;
  return s;
}

DistanceField distanceField(const Costmap& c, const CellBox& box, const CostSet& sources, int max_cells) {
  DistanceField f;
  f.box = box.clipped(c.width(), c.height());
  if (f.box.empty()) return f;
  if (max_cells <= kBoundedUpTo) {
    boundedField(c, sources, max_cells, f);
    return f;
  }
  const int w = f.box.width(), h = f.box.height();
  // Columns: cells to the nearest source above or below (runs down, then up), squared.
  std::vector<int32_t> col(static_cast<size_t>(w) * h);
  for (int r = 0; r < h; ++r) {
    const uint8_t* in = &c.costs()[c.index(f.box.x0, f.box.y0 + r)];
    int32_t* out = &col[static_cast<size_t>(r) * w];
    const int32_t* prev = r > 0 ? out - w : nullptr;
    for (int i = 0; i < w; ++i) out[i] = sources[in[i]] ? 0 : (prev && prev[i] < kFar ? prev[i] + 1 : kFar);
  }
  for (int r = h - 2; r >= 0; --r) {
    int32_t* out = &col[static_cast<size_t>(r) * w];
    const int32_t* next = out + w;
    for (int i = 0; i < w; ++i) out[i] = std::min(out[i], next[i] < kFar ? next[i] + 1 : kFar);
  }
  // A column farther than max_cells from its sources cannot bring any cell within max_cells: left out.
  for (int32_t& v : col) v = v <= max_cells ? v * v : kFar;
  // Rows: the lower envelope of the columns' parabolas.
  f.d2.resize(col.size());
  std::vector<int> v(static_cast<size_t>(w));
  std::vector<Cross> z(static_cast<size_t>(w) + 1);
  for (int r = 0; r < h; ++r) {
    const int32_t* in = &col[static_cast<size_t>(r) * w];
    int32_t* out = &f.d2[static_cast<size_t>(r) * w];
    envelope(in, out, w, v, z);
  }
  return f;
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
