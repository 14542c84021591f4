#include "fleet_mapping/mapping/loop_closure.h"

#include <algorithm>
#include <cmath>

#include "fleet_mapping/common/pose_lift.h"
#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/common/stopwatch.h"
#include "fleet_mapping/mapping/depth_odometry.h"
#include "fleet_mapping/mapping/mapper_params.h"

namespace fleet_mapping {
namespace mapping {
namespace {

BandScan placed(const BandScan& scan, const Pose2D& parent_T_scan) {
  return scan.transformed(parent_T_scan.x, parent_T_scan.y, parent_T_scan.yaw);
}

}  // namespace

void LoopClosureSettings::validate() const {
  require(node_spacing > 0.0 && node_turn > 0.0, "node_spacing", "node_spacing and node_turn must be > 0");
  require(submap_nodes >= 2, "submap_nodes", "must be >= 2");
  require(skip_recent_submaps >= 1, "skip_recent_submaps", "must be >= 1 (the current submap is still growing)");
  require(search_radius > 0.0, "search_radius", "must be > 0 m");
  require(min_loop_score > 0.0 && min_loop_score <= 1.0, "min_loop_score", "must be in (0, 1]");
  require(odom_sigma_xy > 0.0 && odom_sigma_yaw > 0.0 && loop_sigma_xy > 0.0 && loop_sigma_yaw > 0.0, "odom_sigma_xy",
          "sigmas must be > 0");
  matcher.validate();
  graph.validate();
}

LoopClosureSettings readLoopClosureSettings(const ParamSource& p, const std::string& ns) {
  LoopClosureSettings s;
  p.read(ns + "node_spacing", s.node_spacing);
  p.readDegrees(ns + "node_turn_deg", s.node_turn);
  p.read(ns + "submap_nodes", s.submap_nodes);
  p.read(ns + "skip_recent_submaps", s.skip_recent_submaps);
  p.read(ns + "search_radius", s.search_radius);
  p.read(ns + "min_loop_score", s.min_loop_score);
  p.read(ns + "degenerate_below", s.degenerate_below);
  p.read(ns + "loop_sigma_xy", s.loop_sigma_xy);
  p.read(ns + "loop_sigma_yaw", s.loop_sigma_yaw);
  s.matcher = readMatcherSettings(p, ns + "matcher/", s.matcher);
  s.validate();
  return s;
}

LoopClosingMapper::LoopClosingMapper(const MapperSettings& mapping, const MatcherSettings& live_matching,
                                     const LoopClosureSettings& loops)
    : s_(loops), live_(mapping, live_matching), inserter_(mapping), loop_matcher_(loops.matcher) {
  s_.validate();
}

InsertReport LoopClosingMapper::insert(const PointView& cloud, const Eigen::Isometry3d& odom_T_sensor) {
  InsertReport r = live_.insert(cloud, odom_T_sensor);
  last_ = {};
  if (!r.inserted) return last_.why = "frame not inserted", r;
  const Pose2D odom = flattenPose(odom_T_sensor);  // the sensor's frame: any fixed heading on it will do
  if (!dueForNode(odom)) return last_.why = "not a node", r;
  addNode(odom);
  last_.node_added = true;
  const auto t0 = SteadyClock::now();
  const bool loop = tryLoop(nodes_.size() - 1);
  last_.search_ms = msSince(t0);
  if (loop) optimiseAndRender();
  return r;
}

bool LoopClosingMapper::dueForNode(const Pose2D& odom) const {
  if (nodes_.empty()) return true;
  const Pose2D& last = nodes_.back().odom;
  return std::hypot(odom.x - last.x, odom.y - last.y) >= s_.node_spacing ||
         std::abs(wrapAngle(odom.yaw - last.yaw)) >= s_.node_turn;
}

// The newest frame as a node (its scan kept in its own frame), joined to the one before by what the live mapper
// made of the step, and drawn into its submap.
void LoopClosingMapper::addNode(const Pose2D& odom) {
  Node n;
  n.odom = odom;
  n.estimate = compose(live_.mapToOdom(), odom);
  n.scan = placed(live_.lastScan(), inverse(n.estimate));
  const size_t k = nodes_.size();
  if (k % static_cast<size_t>(s_.submap_nodes) == 0) submaps_.push_back(Submap{k, TiledGrid(live_.settings().resolution)});
  n.submap = submaps_.size() - 1;
  graph_.addPose(n.estimate);
  if (k > 0) {
    const Pose2D step = compose(inverse(nodes_.back().estimate), n.estimate);
    const double d = std::hypot(step.x, step.y), a = std::abs(step.yaw);
    graph_.addEdge({k - 1, k, step, s_.odom_sigma_xy + s_.odom_sigma_xy_per_m * d,
                    s_.odom_sigma_yaw + s_.odom_sigma_yaw_per_rad * a + s_.odom_sigma_yaw_per_m * d, false});
  }
  Submap& sm = submaps_.back();
  const Pose2D& submap_origin = sm.first_node == k ? n.estimate : nodes_[sm.first_node].estimate;
  inserter_.insert(placed(n.scan, compose(inverse(submap_origin), n.estimate)), sm.grid);
  nodes_.push_back(std::move(n));
}

// The submap old enough to be a loop whose first node is nearest the node's estimate, within reach; -1: none.
long LoopClosingMapper::nearestOldSubmap(const Node& n) const {
  const long newest_candidate = static_cast<long>(n.submap) - s_.skip_recent_submaps;
  double best_d = s_.search_radius;
  long pick = -1;
  for (long j = 0; j <= newest_candidate; ++j) {
    const Pose2D& o = nodes_[submaps_[j].first_node].estimate;
    const double d = std::hypot(o.x - n.estimate.x, o.y - n.estimate.y);
    if (d < best_d) best_d = d, pick = j;
  }
  return pick;
}

// The node's scan matched against the nearest old submap within reach; a good, well-pinned match becomes a loop
// edge from the submap's first node.
bool LoopClosingMapper::tryLoop(size_t k) {
  const Node& n = nodes_[k];
  if (pinsOneWayOnly(scanConstraint(n.scan, s_.matcher.max_range), s_.degenerate_below))
    return last_.why = "scan pins one direction only", false;
  const long pick = nearestOldSubmap(n);
  if (pick < 0) return last_.why = "no old submap within reach", false;
  const Submap& sm = submaps_[pick];
  const Pose2D predicted = compose(inverse(nodes_[sm.first_node].estimate), n.estimate);  // in the submap
  const BandScan scan = placed(n.scan, predicted);
  const MatchResult m = loop_matcher_.match(scan.hitPoints(s_.matcher.max_range), scan.origin, sm.grid, occupiedSteps(live_.settings()));
  last_.submap = static_cast<size_t>(pick), last_.score = m.score;
  if (!m.ok) return last_.why = "loop match refused: " + m.why, false;
  if (m.score < s_.min_loop_score || !m.pinned_x || !m.pinned_y) return last_.why = "loop match too weak or unpinned", false;
  graph_.addEdge({sm.first_node, k, compose(m.correction, predicted), s_.loop_sigma_xy, s_.loop_sigma_yaw, true});
  return true;
}

// Optimises the graph, moves every node, draws the live map again from their scans and moves map -> odom with
// the newest node.
void LoopClosingMapper::optimiseAndRender() {
  const Pose2D before = nodes_.back().estimate;
  const auto t0 = SteadyClock::now();
  graph_.optimise(s_.graph);
  last_.optimise_ms = msSince(t0);
  const auto t1 = SteadyClock::now();
  std::vector<BandScan> scans;
  scans.reserve(nodes_.size());
  for (size_t i = 0; i < nodes_.size(); ++i) {
    nodes_[i].estimate = graph_.poses()[i];
    scans.push_back(placed(nodes_[i].scan, nodes_[i].estimate));
  }
  live_.rebuild(scans);
  last_.render_ms = msSince(t1);
  live_.setMapToOdom(compose(nodes_.back().estimate, inverse(nodes_.back().odom)));
  last_.loop_closed = true;
  last_.correction = compose(inverse(before), nodes_.back().estimate);
  ++loops_;
}

}  // namespace mapping
}  // namespace fleet_mapping
