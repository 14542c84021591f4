#include "fleet_mapping/ros/exploration_markers.h"

#include <algorithm>
#include <cmath>

#include "fleet_mapping/ros/conversions.h"

namespace fleet_mapping {
namespace ros_conv {
namespace {

geometry_msgs::Point at(const Eigen::Vector2d& p, double z = 0.05) { return toPoint(p, z); }

visualization_msgs::Marker marker(const std::string& ns, int id, int type, const std::string& frame,
                                  const ros::Time& stamp, float r, float g, float b) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame, m.header.stamp = stamp;
  m.ns = ns, m.id = id, m.type = type, m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.color.r = r, m.color.g = g, m.color.b = b, m.color.a = 0.9f;
  return m;
}

// A tree's edges as one line list.
visualization_msgs::Marker tree(const exploration::RrtFrontierDetector& t, const std::string& ns, int id,
                                const std::string& frame, const ros::Time& stamp, float r, float g, float b) {
  visualization_msgs::Marker m = marker(ns, id, visualization_msgs::Marker::LINE_LIST, frame, stamp, r, g, b);
  m.scale.x = 0.01;
  for (size_t i = 0; i < t.nodes(); ++i)
    if (t.parents()[i] >= 0) m.points.push_back(at(t.tree()[t.parents()[i]], 0.02)), m.points.push_back(at(t.tree()[i], 0.02));
  return m;
}

}  // namespace

visualization_msgs::MarkerArray explorationMarkers(const exploration::Explorer& e, const std::string& frame,
                                                   const ros::Time& stamp) {
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  out.markers.push_back(clear);
  visualization_msgs::Marker f = marker("frontiers", 0, visualization_msgs::Marker::SPHERE_LIST, frame, stamp, 1.0f, 0.5f, 0.0f);
  f.scale.x = f.scale.y = f.scale.z = 0.15;
  for (const exploration::Frontier& fr : e.frontiers()) f.points.push_back(at(fr.point));
  out.markers.push_back(f);
  for (size_t i = 0; i < e.goals().size(); ++i) {
    const exploration::RobotGoal& g = e.goals()[i];
    if (!g.has_goal) continue;
    visualization_msgs::Marker a = marker("goals", static_cast<int>(i), visualization_msgs::Marker::ARROW, frame, stamp, 0.1f, 0.9f, 0.2f);
    a.scale.x = 0.05, a.scale.y = 0.12, a.scale.z = 0.12;
    a.points = {at(g.approach, 0.1), at(g.frontier, 0.1)};
    out.markers.push_back(a);
  }
  if (e.globalTree().nodes() > 0) out.markers.push_back(tree(e.globalTree(), "global_tree", 0, frame, stamp, 0.3f, 0.3f, 1.0f));
  for (size_t i = 0; i < e.goals().size(); ++i)
    if (e.localTree(i).nodes() > 0) out.markers.push_back(tree(e.localTree(i), "local_trees", static_cast<int>(i), frame, stamp, 0.0f, 0.8f, 0.8f));
  return out;
}

}  // namespace ros_conv
}  // namespace fleet_mapping
