#pragma once
// The building's static map kept current with the infrastructure cameras' obstacles: the source map from
// ~map_file (map_server's yaml) or the `map_in` topic (a mapper's or the merger's map), every `obstacles` change
// applied (a moved box cleared where the map had it, marked where it is; walls never erased), the result
// published latched on `map` for the planner, the costmap and the merger. Every update is logged.
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>

#include <map>
#include <string>

#include "fleet_mapping/ObstacleArray.h"
#include "fleet_mapping/infrastructure/map_obstacle_edits.h"

namespace fleet_mapping {

class StaticMapUpdateNode {
 public:
  StaticMapUpdateNode(ros::NodeHandle nh, ros::NodeHandle pnh);  // throws on bad settings or an unreadable map file

 private:
  void onSource(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onObstacles(const ObstacleArray::ConstPtr& msg);
  bool placeObstacle(const Obstacle& o);
  void publish();

  ros::NodeHandle nh_, pnh_;
  std::string frame_ = "map";
  std::unique_ptr<infrastructure::MapObstacleEdits> edits_;
  std::map<uint32_t, infrastructure::Footprint> placed_;  // where each obstacle is in the published map
  ObstacleArray::ConstPtr pending_;                       // obstacles that came before any map
  ros::Subscriber source_sub_, obstacles_sub_;
  ros::Publisher map_pub_;
};

}  // namespace fleet_mapping
