#include "fleet_mapping/fleet_run/run_figures.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "fleet_mapping/common/pose_lift.h"
#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/eval/exploration_run.h"
#include "fleet_mapping/eval/mapping_run.h"
#include "fixed_text.h"

namespace fleet_mapping {
namespace fleet_run {

void ScoringSettings::validate() const {
  require(resolution > 0.0, "resolution", "must be > 0 m");
  require(wall_tolerance >= 0.0, "wall_tolerance", "must be >= 0 m");
  require(band_high > band_low, "band_high", "must be above band_low");
  require(robot_radius >= 0.0, "robot_radius", "must be >= 0 m");
  require(align_window >= 0.0 && align_window <= 5.0, "align_window", "must be in [0, 5] m");
  require(align_window_deg >= 0.0 && align_window_deg <= 45.0, "align_window_deg", "must be in [0, 45] deg");
}

namespace {

// A map (its frame at world_T_map) resampled onto the truth's grid: per truth cell 1 free, 2 wall, 0 unknown, as
// the map's cells that fall in it say (a wall anywhere in it wins, then free).
cv::Mat mappedOnTruth(const OccupancyGridData& map, const Pose2D& world_T_map, const GridGeometry& truth) {
  cv::Mat out = cv::Mat::zeros(truth.height, truth.width, CV_8U);
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      const int8_t v = map.at(x, y);
      if (v < 0) continue;
      const Eigen::Vector2i c = truth.cellOf(transformPoint(world_T_map, map.centreOf({x, y})));
      if (!truth.inside(c.x(), c.y())) continue;
      uint8_t& o = out.at<uint8_t>(c.y(), c.x());
      o = std::max<uint8_t>(o, v >= 65 ? 2 : (v <= 19 ? 1 : o));
    }
  return out;
}

// Distance (cells) from each cell to the nearest cell where mask is set.
cv::Mat distanceTo(const cv::Mat& mask) {
  cv::Mat d;
  cv::distanceTransform(mask == 0, d, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  return d;
}

struct WallScore {
  double precision = 0.0, recall = 0.0, coverage = 0.0;
};

// What every map of a run is scored against, made once: the true walls, the reachable free cells and the cells
// beside them, each cell's distance to the nearest true wall, and the tolerance.
struct TruthWalls {
  const OccupancyGridData* truth = nullptr;
  cv::Mat wall, reach, near_reach, to_wall;  // distances in cells
  double tolerance = 0.0;                    // cells
};

TruthWalls truthWalls(const OccupancyGridData& truth, const ScoringSettings& s) {
  TruthWalls t;
  t.truth = &truth;
  t.wall.create(truth.height, truth.width, CV_8U), t.reach.create(truth.height, truth.width, CV_8U);
  for (int y = 0; y < truth.height; ++y)
    for (int x = 0; x < truth.width; ++x) t.wall.at<uint8_t>(y, x) = truth.at(x, y) == 100, t.reach.at<uint8_t>(y, x) = truth.at(x, y) == 0;
  cv::dilate(t.reach, t.near_reach, cv::Mat::ones(3, 3, CV_8U));
  t.to_wall = distanceTo(t.wall);
  // In cells, so a cell exactly wall_tolerance away counts (in metres 2 x 0.05f is above 0.1).
  t.tolerance = s.wall_tolerance / truth.resolution + 1e-6;
  return t;
}

// Precision: mapped walls near a true wall; recall: true wall faces (walls beside reachable free space) near a
// mapped wall; coverage: reachable free cells the map knows.
WallScore scoreWalls(const TruthWalls& t, const cv::Mat& mapped) {
  const cv::Mat to_mapped = distanceTo(mapped == 2);
  size_t walls = 0, right = 0, faces = 0, found = 0, free = 0, known = 0;
  for (int y = 0; y < mapped.rows; ++y)
    for (int x = 0; x < mapped.cols; ++x) {
      const uint8_t m = mapped.at<uint8_t>(y, x);
      if (m == 2) ++walls, right += t.to_wall.at<float>(y, x) <= t.tolerance;
      if (t.wall.at<uint8_t>(y, x) && t.near_reach.at<uint8_t>(y, x)) ++faces, found += to_mapped.at<float>(y, x) <= t.tolerance;
      if (t.reach.at<uint8_t>(y, x)) ++free, known += m != 0;
    }
  auto share = [](size_t a, size_t b) { return b ? static_cast<double>(a) / b : 0.0; };
  return {share(right, walls), share(found, faces), share(known, free)};
}

// The map's wall cells' centres, in its frame, at most one per `spacing` cells each way (a 1 cm map searched on 5 cm).
std::vector<Eigen::Vector2d> wallPoints(const OccupancyGridData& map, double spacing) {
  const int step = std::max(1, static_cast<int>(std::floor(spacing / map.resolution + 1e-9)));
  auto firstWall = [&](int x0, int y0, Eigen::Vector2d& p) {  // the block's first wall cell stands for it
    for (int y = y0; y < std::min(map.height, y0 + step); ++y)
      for (int x = x0; x < std::min(map.width, x0 + step); ++x)
        if (map.at(x, y) >= 65) return p = map.centreOf({x, y}), true;
    return false;
  };
  std::vector<Eigen::Vector2d> out;
  Eigen::Vector2d p;
  for (int y0 = 0; y0 < map.height; y0 += step)
    for (int x0 = 0; x0 < map.width; x0 += step)
      if (firstWall(x0, y0, p)) out.push_back(p);
  return out;
}

// How well the points (map frame, its frame at world_T_map) lie on true walls: the share within the tolerance
// (cells), ties (it is flat while every point stays within) broken by how near: per point 1 on a wall, falling
// linearly to 0 at the tolerance.
double fitToWalls(const std::vector<Eigen::Vector2d>& points, const Pose2D& world_T_map, const TruthWalls& t) {
  size_t n = 0, within = 0;
  double near = 0.0;
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2i c = t.truth->cellOf(transformPoint(world_T_map, p));
    if (!t.truth->inside(c.x(), c.y())) continue;
    const double d = t.to_wall.at<float>(c.y(), c.x());
    ++n, within += d <= t.tolerance, near += std::max(0.0, 1.0 - d / t.tolerance);
  }
  return n ? (within + 1e-3 * near) / n : 0.0;
}

// Where within the window the map's walls fit the true ones best (fitToWalls); the offset is
// in the map's frame: the map scored at world_T_map * offset.
Alignment bestAlignment(const OccupancyGridData& map, const Pose2D& world_T_map, const TruthWalls& t,
                        const ScoringSettings& s) {
  const double step = 0.5 * t.truth->resolution;
  const std::vector<Eigen::Vector2d> points = wallPoints(map, t.truth->resolution);
  Alignment a;
  a.window_m = s.align_window, a.window_deg = s.align_window_deg;
  double best = fitToWalls(points, world_T_map, t);
  const int nt = static_cast<int>(std::floor(s.align_window / step + 1e-9)), nr = static_cast<int>(std::floor(s.align_window_deg / 0.25 + 1e-9));
  for (int r = -nr; r <= nr; ++r)
    for (int ix = -nt; ix <= nt; ++ix)
      for (int iy = -nt; iy <= nt; ++iy) {
        const Pose2D offset{ix * step, iy * step, r * 0.25 * M_PI / 180.0};
        const double fit = fitToWalls(points, compose(world_T_map, offset), t);
        if (fit > best + 1e-12) best = fit, a.offset = offset;
      }
  return a;
}

// The map scored where its walls fit best within the window.
WallScore alignedScore(const OccupancyGridData& map, const Pose2D& world_T_map, const TruthWalls& t,
                       const ScoringSettings& s, Alignment& a) {
  a = bestAlignment(map, world_T_map, t, s);
  a.precision_as_given = scoreWalls(t, mappedOnTruth(map, world_T_map, *t.truth)).precision;
  return scoreWalls(t, mappedOnTruth(map, compose(world_T_map, a.offset), *t.truth));
}

// Each robot's own map at its true spawn pose (its mapping error alone), and how far the merger's placement of it
// is from the truth (the reference frame's spawn to the robot's).
void scoreRobots(const RunInputs& in, const TruthWalls& truth, const ScoringSettings& s, RunFigures& f) {
  for (const auto& [name, r] : in.log->robots) {
    RobotFigures rf;
    rf.robot = name, rf.placed = r.placed;
    const sim::RobotSpawn* spawn = in.world->findRobot(name);
    const auto map = in.robot_maps.find(name);
    if (spawn && map != in.robot_maps.end()) {
      const WallScore w = alignedScore(map->second, spawn->pose, truth, s, rf.own_alignment);
      rf.own_precision = w.precision, rf.own_recall = w.recall;
    }
    if (spawn && r.placed) {
      const Pose2D truth_T = compose(inverse(in.world_T_merged), spawn->pose), placed{r.placed_x, r.placed_y, r.placed_yaw};
      rf.placement_error_m = std::hypot(truth_T.x - placed.x, truth_T.y - placed.y);
      rf.placement_error_deg = std::abs(wrapAngle(truth_T.yaw - placed.yaw)) * 180.0 / M_PI;
    }
    f.robot_figures.push_back(rf);
  }
}

void scoreObjects(const RunInputs& in, RunFigures& f) {
  for (const auto& [robot, objects] : in.robot_objects) {
    const sim::RobotSpawn* spawn = in.world->findRobot(robot);
    if (!spawn) continue;
    for (const mapping::MapObject& o : objects) {
      ObjectFound found{robot, o.name};
      const Eigen::Vector2d p = transformPoint(spawn->pose, o.position.head<2>());
      found.x = p.x(), found.y = p.y();
      for (const sim::WorldObject& w : in.world->objects)
        if (w.name == o.name) {
          const double e = (w.position.head<2>() - p).norm();
          found.error = found.error < 0.0 ? e : std::min(found.error, e);
        }
      f.objects.push_back(found);
      f.object_error_max_m = std::max(f.object_error_max_m, found.error);
    }
  }
}

void scoreLog(const RunLog& log, RunFigures& f) {
  f.robots = log.robots.size();
  for (const auto& [name, r] : log.robots) {
    f.robots_placed += placedAtEnd(log, name);
    f.collisions += r.collisions;
    f.bytes_per_s_per_robot_max = std::max(f.bytes_per_s_per_robot_max, r.bytes_sent + r.bytes_received);
  }
  f.run_minutes = log.wall_minutes;
  f.end_reason = log.end_reason;
}

}  // namespace

RunFigures scoreRun(const RunInputs& in, const ScoringSettings& s) {
  s.validate();
  if (!in.world || !in.log) throw SettingsError("scoreRun: the world and the run's log are required");
  if (in.world->robots.empty()) throw SettingsError("scoreRun: the world has no robots");
  RunFigures f;
  const Pose2D start = in.world->robots.front().pose;
  OccupancyGridData truth = eval::groundTruthGrid(*in.world, s.resolution, s.band_low, s.band_high, start);
  if (s.robot_radius > 0.0) truth = eval::drivableArea(std::move(truth), s.robot_radius, {start.x, start.y});
  const TruthWalls walls = truthWalls(truth, s);
  const WallScore w = alignedScore(in.merged, in.world_T_merged, walls, s, f.merged_alignment);
  f.merged_wall_precision = w.precision, f.merged_wall_recall = w.recall, f.coverage = w.coverage;
  scoreRobots(in, walls, s, f);
  scoreObjects(in, f);
  scoreLog(*in.log, f);
  return f;
}

std::vector<Check> checkRun(const RunFigures& f, const Bounds& b) {
  std::vector<Check> c;
  c.push_back({"coverage", fixedText(f.coverage, 3), ">= " + fixedText(b.coverage, 2), f.coverage >= b.coverage});
  c.push_back({"robots placed", std::to_string(f.robots_placed) + " of " + std::to_string(f.robots), "all",
               f.robots > 0 && f.robots_placed == f.robots});
  c.push_back({"merged wall precision", fixedText(f.merged_wall_precision, 3), ">= " + fixedText(b.precision, 2), f.merged_wall_precision >= b.precision});
  c.push_back({"merged wall recall", fixedText(f.merged_wall_recall, 3), ">= " + fixedText(b.recall, 2), f.merged_wall_recall >= b.recall});
  if (b.objects_expected)
    c.push_back({"object error max", f.object_error_max_m < 0.0 ? "none found" : fixedText(f.object_error_max_m, 3) + " m",
                 "<= " + fixedText(b.object_error_m, 2) + " m", f.object_error_max_m >= 0.0 && f.object_error_max_m <= b.object_error_m});
  c.push_back({"collisions", std::to_string(f.collisions), "<= " + std::to_string(b.collisions), f.collisions <= b.collisions});
  c.push_back({"run time", fixedText(f.run_minutes, 1) + " min", "<= " + fixedText(b.minutes, 0) + " min", f.run_minutes <= b.minutes});
  c.push_back({"ended by itself", f.end_reason, "explored", f.end_reason == "explored"});
  return c;
}

std::string summaryText(const RunFigures& f) {
  std::string s;
  s += "coverage: " + fixedText(f.coverage, 3) + " fraction\n";
  s += "robots_placed: " + std::to_string(f.robots_placed) + " count (of " + std::to_string(f.robots) + ")\n";
  s += "merged_wall_precision: " + fixedText(f.merged_wall_precision, 3) + " fraction\n";
  s += "merged_wall_recall: " + fixedText(f.merged_wall_recall, 3) + " fraction\n";
  s += "object_error_max_m: " + (f.object_error_max_m < 0.0 ? std::string("none") : fixedText(f.object_error_max_m, 3)) + " m\n";
  s += "collisions: " + std::to_string(f.collisions) + " count\n";
  s += "run_minutes: " + fixedText(f.run_minutes, 1) + " min\n";
  s += "bytes_per_s_per_robot_max: " + fixedText(f.bytes_per_s_per_robot_max, 0) + " B/s\n";
  const Alignment& a = f.merged_alignment;  // the walls' best fit moved the merged map's frame by this
  s += "merged_wall_precision_as_given: " + fixedText(a.precision_as_given, 3) + " fraction\n";
  s += "merged_alignment_m: " + fixedText(std::hypot(a.offset.x, a.offset.y), 3) + " m\n";
  s += "merged_alignment_deg: " + fixedText(a.offset.yaw * 180.0 / M_PI, 2) + " deg\n";
  return s;
}

}  // namespace fleet_run
}  // namespace fleet_mapping
