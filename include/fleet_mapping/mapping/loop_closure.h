#pragma once
// Loop closure for one robot's map (Cartographer's shape, in 2D and small): every `node_spacing` of travel the
// frame's band scan becomes a pose-graph node; every `submap_nodes` nodes make a submap, a grid of their own
// frozen in the frame of its first node. Each new node is matched, over a wide window (branch and bound), against
// the finished submaps near where it thinks it is; a match that is good, pinned in both directions and from a
// scan whose shape pins both becomes a loop constraint; the graph (odometry edges between consecutive nodes) is
// optimised, the live map re-rendered from every node's scan at its new pose, and map -> odom moved with the
// newest node. Between loops the live Mapper (its own matching, if on) runs as before.
#include <memory>
#include <string>
#include <vector>

#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/mapping/mapper.h"
#include "fleet_mapping/mapping/pose_graph.h"

namespace fleet_mapping {
namespace mapping {

struct LoopClosureSettings {
  double node_spacing = 0.25;               // m of travel between nodes
  double node_turn = 10.0 * M_PI / 180.0;   // or this much turning
  int submap_nodes = 20;                    // nodes per submap
  int skip_recent_submaps = 2;              // the newest submaps are not loop candidates (the live match covers them)
  double search_radius = 5.0;               // m: submaps whose origin is this near the node's estimate are tried
  MatcherSettings matcher = loopMatcher();  // the wide search
  double min_loop_score = 0.55;             // mean point score a loop's match must reach
  double degenerate_below = 0.05;           // the node scan's shape must pin both directions (depth odometry's test)
  double odom_sigma_xy = 0.01, odom_sigma_xy_per_m = 0.05;  // odometry edges: sigma = base + per_m * distance
  double odom_sigma_yaw = 0.005, odom_sigma_yaw_per_rad = 0.05, odom_sigma_yaw_per_m = 0.01;
  double loop_sigma_xy = 0.02, loop_sigma_yaw = 0.01;
  PoseGraphSettings graph;
  void validate() const;  // throws SettingsError naming the field

  static MatcherSettings loopMatcher() {
    MatcherSettings m;
    m.linear_window = 0.6;
    m.angular_window = 8.0 * M_PI / 180.0;
    m.angular_step = 0.2 * M_PI / 180.0;
    m.prior_weight = 0.01;  // the prediction is where drift left it: barely a prior
    m.min_score = 0.5;
    m.min_map_cells = 200;
    m.min_points = 80;
    m.score_over_all_points = true;
    return m;
  }
};

struct LoopClosureReport {
  bool node_added = false;
  bool loop_closed = false;
  size_t submap = 0;          // the loop's submap
  double score = 0.0;
  Pose2D correction;          // newest node: optimised against before
  double search_ms = 0.0, optimise_ms = 0.0, render_ms = 0.0;
  std::string why;            // why no loop was tried or found (for the curious)
};

// Defaults overlaid with the keys under `ns` (config/mapper.yaml's loop_closure/...), validated.
LoopClosureSettings readLoopClosureSettings(const ParamSource& p, const std::string& ns = "loop_closure/");

class LoopClosingMapper {
 public:
  LoopClosingMapper(const MapperSettings& mapping, const MatcherSettings& live_matching, const LoopClosureSettings& loops);

  // As Mapper::insert; then maybe a node, a loop search and, on a loop, an optimisation and a re-render.
  InsertReport insert(const PointView& cloud, const Eigen::Isometry3d& odom_T_sensor);
  const LoopClosureReport& lastLoopReport() const { return last_; }

  Mapper& live() { return live_; }
  const Mapper& live() const { return live_; }
  const Pose2D& mapToOdom() const { return live_.mapToOdom(); }
  void setMapToOdom(const Pose2D& p) { live_.setMapToOdom(p); }
  size_t nodes() const { return nodes_.size(); }
  size_t submaps() const { return submaps_.size(); }
  size_t loopsClosed() const { return loops_; }

 private:
  struct Node {
    Pose2D odom;       // the sensor's planar pose in odom when it was taken
    Pose2D estimate;   // its pose in the map (optimised)
    BandScan scan;     // in the sensor's own frame (origin 0, bearing 0 forward)
    size_t submap = 0;
  };
  struct Submap {
    size_t first_node = 0;
    TiledGrid grid;    // in the first node's frame
  };

  bool dueForNode(const Pose2D& odom) const;
  void addNode(const Pose2D& odom);
  long nearestOldSubmap(const Node& n) const;
  bool tryLoop(size_t node);
  void optimiseAndRender();

  LoopClosureSettings s_;
  Mapper live_;
  GridInserter inserter_;
  ScanMatcher loop_matcher_;
  std::vector<Node> nodes_;
  std::vector<Submap> submaps_;
  PoseGraph graph_;
  LoopClosureReport last_;
  size_t loops_ = 0;
};

}  // namespace mapping
}  // namespace fleet_mapping
