#include "fleet_mapping/infrastructure/map_obstacle_edits.h"

#include <algorithm>
#include <cmath>

#include "fleet_mapping/common/polygon_cells.h"
#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace infrastructure {
namespace {

constexpr int8_t kFree = 0, kOccupied = 100;
enum AreaCell : uint8_t { kOut, kRing, kInside, kKept, kBlob };  // the cleared area: the footprint and its margin

double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = ab.squaredNorm() > 0.0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// Cell box around a footprint grown by margin, clipped to the grid (empty when it misses it or is not finite).
CellBox cellBoxOf(const GridGeometry& g, const Footprint& f, double margin) {
  CellBox box{1 << 30, 1 << 30, -(1 << 30), -(1 << 30)};
  for (const Eigen::Vector2d& p : f) {
    if (!p.allFinite()) return {};
    const Eigen::Vector2d q = g.toGrid(p) / g.resolution;
    const double m = margin / g.resolution + 1.0, lim = 1e9;
    box.x0 = std::min<double>(box.x0, std::max(-lim, std::floor(q.x() - m)));
    box.y0 = std::min<double>(box.y0, std::max(-lim, std::floor(q.y() - m)));
    box.x1 = std::max<double>(box.x1, std::min(lim, std::ceil(q.x() + m)));
    box.y1 = std::max<double>(box.y1, std::min(lim, std::ceil(q.y() + m)));
  }
  return f.size() < 3 ? CellBox{} : box.clipped(g.width, g.height);
}

size_t index(const CellBox& box, int x, int y) { return static_cast<size_t>(y - box.y0) * box.width() + (x - box.x0); }

}  // namespace

void MapEditSettings::validate() const {
  auto need = [](bool ok, const char* field, const char* why) {
    if (!ok) throw SettingsError(std::string("map edits ") + field + ": " + why);
  };
  need(clear_margin >= 0.0 && clear_margin < 2.0, "clear_margin", "must be in [0, 2) m");
  need(max_side > 0.0 && std::isfinite(max_side), "max_side", "must be > 0 m");
  need(occupied_threshold >= 1 && occupied_threshold <= 100, "occupied_threshold", "must be in [1, 100]");
}

MapObstacleEdits::MapObstacleEdits(const MapEditSettings& s) : s_(s) { s_.validate(); }

void MapObstacleEdits::setSource(const OccupancyGridData& map) {
  source_ = map;
  replay();
  changed_ = {0, 0, map.width, map.height};
}

bool MapObstacleEdits::usable(const Footprint& f) const {
  if (f.size() < 3) return false;
  for (size_t i = 0, j = f.size() - 1; i < f.size(); j = i++)
    if (!f[i].allFinite() || !((f[i] - f[j]).norm() <= s_.max_side)) return false;
  return true;
}

EditCounts MapObstacleEdits::place(unsigned id, const Footprint& footprint, const Footprint* previous) {
  if (!usable(footprint) || (previous && !usable(*previous))) {
    EditCounts refused;
    refused.refused = true;
    return refused;
  }
  Edits& e = edits_[id];
  if (e.placed && e.current != footprint) e.cleared.push_back(e.current);  // moved: cleared where it was
  else if (!e.placed && previous) e.cleared.push_back(*previous);          // where the source has it
  const std::vector<const Footprint*> touched{&footprint, e.cleared.empty() ? &footprint : &e.cleared.back()};
  e.current = footprint, e.placed = true;
  const OccupancyGridData before = map_;
  replay();
  return diff(before, touched);
}

EditCounts MapObstacleEdits::remove(unsigned id) {
  const auto it = edits_.find(id);
  if (it == edits_.end() || !it->second.placed) return {};
  it->second.cleared.push_back(it->second.current);
  it->second.placed = false;
  const OccupancyGridData before = map_;
  replay();
  return diff(before, {&it->second.cleared.back()});
}

// The source with every place each obstacle left cleared, then every obstacle marked where it is.
void MapObstacleEdits::replay() {
  map_ = source_;
  kept_ = 0;
  if (map_.data.empty()) return;
  for (const auto& [id, e] : edits_)
    for (const Footprint& f : e.cleared) clear(f);
  for (const auto& [id, e] : edits_)
    if (e.placed) mark(e.current);
}

// Occupied cells within clear_margin of f become free, but for those a structure from outside reaches.
void MapObstacleEdits::clear(const Footprint& f) {
  const CellBox box = cellBoxOf(map_, f, s_.clear_margin);
  if (box.empty()) return;
  std::vector<uint8_t> in(static_cast<size_t>(box.width()) * box.height(), kOut);
  auto at = [&](int x, int y) -> uint8_t& { return in[index(box, x, y)]; };
  forEachPolygonSpan(map_, f, box, [&](int y, int a, int b) { std::fill_n(&at(a, y), b - a + 1, kInside); });
  for (int y = box.y0; y < box.y1; ++y)
    for (int x = box.x0; x < box.x1; ++x)
      for (size_t i = 0, j = f.size() - 1; at(x, y) == kOut && i < f.size(); j = i++)
        if (segmentDistance(map_.centreOf({x, y}), f[j], f[i]) <= s_.clear_margin) at(x, y) = kRing;
  keepTouchingRing(box, in);
  keepWalls(box, in);
  for (int y = box.y0; y < box.y1; ++y)
    for (int x = box.x0; x < box.x1; ++x)
      if ((at(x, y) == kBlob || at(x, y) == kInside) && occupied(map_, x, y))
        map_.data[static_cast<size_t>(y) * map_.width + x] = kFree;
}

// The margin takes only the object's own blob: occupied ring cells joined through occupied ring cells to an
// occupied cell beyond the area or to an unknown cell are kept, then those joined to the footprint's occupied
// cells by a side become the blob; the ring's other occupied cells (specks, wall ends) are kept too.
void MapObstacleEdits::keepTouchingRing(const CellBox& box, std::vector<uint8_t>& in) {
  std::vector<Eigen::Vector2i> beyond, inside;
  for (int y = box.y0 - 1; y <= box.y1; ++y)
    for (int x = box.x0 - 1; x <= box.x1; ++x) {
      if (!source_.inside(x, y)) continue;
      const uint8_t c = box.contains(x, y) ? in[index(box, x, y)] : static_cast<uint8_t>(kOut);
      const int8_t v = source_.data[static_cast<size_t>(y) * source_.width + x];
      if (v < 0 || (c == kOut && v >= s_.occupied_threshold)) beyond.emplace_back(x, y);  // unknown: a wall's far side
      if (c == kInside && v >= s_.occupied_threshold) inside.emplace_back(x, y);
    }
  spreadInRing(box, in, beyond, kKept);
  spreadInRing(box, in, inside, kBlob);
  for (uint8_t& c : in) c = c == kRing ? static_cast<uint8_t>(kKept) : c;
}

// From the seeds through occupied ring cells, which become value.
void MapObstacleEdits::spreadInRing(const CellBox& box, std::vector<uint8_t>& in, std::vector<Eigen::Vector2i>& todo,
                                    uint8_t value) {
  while (!todo.empty()) {
    const Eigen::Vector2i c = todo.back();
    todo.pop_back();
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = c.x() + dx, ny = c.y() + dy;
        if (value == kBlob && dx && dy) continue;  // the blob grows by sides only: what touches it at a corner stays
        if (!box.contains(nx, ny) || in[index(box, nx, ny)] != kRing || !occupied(source_, nx, ny)) continue;
        in[index(box, nx, ny)] = value, kept_ += value == kKept;
        todo.emplace_back(nx, ny);
      }
  }
}

// Area cells occupied in the source that lie on a wall are kept: along one of 8 directions the
// occupied cells run from the cell out of the area on both sides (a wall through it or along its edge; a
// staircase line counts, a cell's 4-neighbours standing in for it).
void MapObstacleEdits::keepWalls(const CellBox& box, std::vector<uint8_t>& in) {
  auto area = [&](int x, int y) { return box.contains(x, y) && in[index(box, x, y)] != kOut; };
  auto solid = [&](int x, int y) {
    for (const auto& [dx, dy] : {std::pair<int, int>{0, 0}, {1, 0}, {-1, 0}, {0, 1}, {0, -1}})
      if (source_.inside(x + dx, y + dy) && occupied(source_, x + dx, y + dy)) return true;
    return false;
  };
  // From (x, y) along (ux, uy): true when occupied cells lead out of the area.
  auto runsOut = [&](int x, int y, double ux, double uy) {
    for (double t = 0.5;; t += 0.5) {
      const int cx = static_cast<int>(std::lround(x + t * ux)), cy = static_cast<int>(std::lround(y + t * uy));
      if (!area(cx, cy)) return solid(cx, cy);
      if (!solid(cx, cy)) return false;
    }
  };
  for (int y = box.y0; y < box.y1; ++y)
    for (int x = box.x0; x < box.x1; ++x) {
      if (in[index(box, x, y)] != kInside || !occupied(source_, x, y)) continue;
      for (int k = 0; k < 8; ++k) {
        const double a = k * M_PI / 8.0, ux = std::cos(a), uy = std::sin(a);
        if (runsOut(x, y, ux, uy) && runsOut(x, y, -ux, -uy)) {
          in[index(box, x, y)] = kKept, ++kept_;
          break;
        }
      }
    }
}

void MapObstacleEdits::mark(const Footprint& f) {
  const CellBox box = cellBoxOf(map_, f, 0.0);
  bool any = false;
  forEachPolygonSpan(map_, f, box, [&](int y, int a, int b) {
    std::fill_n(&map_.data[static_cast<size_t>(y) * map_.width + a], b - a + 1, kOccupied), any = true;
  });
  if (any || box.empty()) return;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();  // smaller than a cell: the cell under its centre
  for (const Eigen::Vector2d& p : f) c += p / static_cast<double>(f.size());
  const Eigen::Vector2i cell = map_.cellOf(c);
  if (map_.inside(cell.x(), cell.y())) map_.data[static_cast<size_t>(cell.y()) * map_.width + cell.x()] = kOccupied;
}

bool MapObstacleEdits::occupied(const OccupancyGridData& m, int x, int y) const {
  return m.data[static_cast<size_t>(y) * m.width + x] >= s_.occupied_threshold;
}

// What changed between before and now around the footprints touched.
EditCounts MapObstacleEdits::diff(const OccupancyGridData& before, const std::vector<const Footprint*>& touched) {
  EditCounts c;
  c.kept = kept_;
  changed_ = {};
  if (map_.data.empty() || !before.sameGeometry(map_)) return c;
  for (const Footprint* f : touched) changed_ = changed_.united(cellBoxOf(map_, *f, s_.clear_margin));
  for (int y = changed_.y0; y < changed_.y1; ++y)
    for (int x = changed_.x0; x < changed_.x1; ++x) {
      const bool was = occupied(before, x, y), is = occupied(map_, x, y);
      c.cleared += was && !is, c.marked += !was && is;
    }
  return c;
}

}  // namespace infrastructure
}  // namespace fleet_mapping
