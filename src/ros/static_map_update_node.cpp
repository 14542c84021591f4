#include "fleet_mapping/ros/static_map_update_node.h"

#include <set>

#include "fleet_mapping/common/map_file.h"
#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/infrastructure/infrastructure_params.h"
#include "fleet_mapping/ros/box_detection_conversions.h"
#include "fleet_mapping/ros/conversions.h"
#include "fleet_mapping/ros/params.h"

namespace fleet_mapping {

StaticMapUpdateNode::StaticMapUpdateNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  const ros_conv::RosParamSource p(pnh_);
  std::string map_file;
  p.read("map_file", map_file);
  p.read("frame_id", frame_);
  edits_ = std::make_unique<infrastructure::MapObstacleEdits>(infrastructure::readMapEditSettings(p));
  map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
  obstacles_sub_ = nh_.subscribe("obstacles", 5, &StaticMapUpdateNode::onObstacles, this);
  if (!map_file.empty()) {
    edits_->setSource(loadMapFile(map_file));  // throws MapFileError naming the file and field
    ROS_INFO("static map: %s (%d x %d at %.3f m)", map_file.c_str(), edits_->map().width, edits_->map().height,
             edits_->map().resolution);
    publish();
  } else {
    source_sub_ = nh_.subscribe("map_in", 1, &StaticMapUpdateNode::onSource, this);
    ROS_INFO("static map: from %s", source_sub_.getTopic().c_str());
  }
}

void StaticMapUpdateNode::onSource(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  OccupancyGridData grid;
  std::string why;
  if (!ros_conv::fromOccupancyGridMsg(*msg, grid, why)) {
    ROS_WARN_THROTTLE(5.0, "static map: ignoring a bad map on %s (%s); the last one stays", source_sub_.getTopic().c_str(),
                      why.c_str());
    return;
  }
  if (!msg->header.frame_id.empty()) frame_ = msg->header.frame_id;
  edits_->setSource(grid);  // every obstacle edit applied again
  if (pending_) onObstacles(pending_), pending_.reset();
  publish();
}

void StaticMapUpdateNode::onObstacles(const ObstacleArray::ConstPtr& msg) {
  if (!edits_->hasMap()) {
    pending_ = msg;
    return;
  }
  bool changed = false;
  std::set<uint32_t> present;
  for (const Obstacle& o : msg->obstacles) present.insert(o.id), changed |= placeObstacle(o);
  for (auto it = placed_.begin(); it != placed_.end();) {  // the array is the whole state: what it lacks is gone
    if (present.count(it->first)) {
      ++it;
      continue;
    }
    const infrastructure::EditCounts c = edits_->remove(it->first);
    ROS_INFO("static map: obstacle %u gone: %zu cells cleared, %zu kept as walls", it->first, c.cleared, c.kept);
    it = placed_.erase(it), changed = true;
  }
  if (changed) publish();
}

bool StaticMapUpdateNode::placeObstacle(const Obstacle& o) {
  const infrastructure::Footprint f = ros_conv::fromPolygonMsg(o.footprint);
  const auto it = placed_.find(o.id);
  if (it != placed_.end() && it->second == f) return false;
  const infrastructure::Footprint previous = ros_conv::fromPolygonMsg(o.previous_footprint);
  const infrastructure::EditCounts c = edits_->place(o.id, f, o.has_previous ? &previous : nullptr);
  if (c.refused) {
    ROS_WARN("static map: obstacle %u (%s) refused: its footprint is not finite or larger than the editor's max_side",
             o.id, o.label.c_str());
    return false;
  }
  placed_[o.id] = f;
  ROS_INFO("static map: obstacle %u (%s) at (%.2f, %.2f): %zu cells cleared, %zu marked, %zu kept as walls", o.id,
           o.label.c_str(), o.centre.x, o.centre.y, c.cleared, c.marked, c.kept);
  return true;
}

void StaticMapUpdateNode::publish() { map_pub_.publish(ros_conv::toOccupancyGridMsg(edits_->map(), frame_, ros::Time::now())); }

}  // namespace fleet_mapping
