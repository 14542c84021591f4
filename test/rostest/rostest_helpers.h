#pragma once
// Waiting on topics by the wall clock: under /use_sim_time, ros::Time stands still until /clock runs,
// so time limits here are wall seconds.
#include <map_msgs/OccupancyGridUpdate.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>

#include <algorithm>
#include <functional>
#include <vector>

namespace fm_rostest {

// Spins until done() or wall_seconds pass; returns done().
inline bool spinUntil(const std::function<bool()>& done, double wall_seconds) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_seconds);
  while (ros::ok() && !done() && ros::WallTime::now() < end) {
    ros::spinOnce();
    ros::WallDuration(0.005).sleep();
  }
  return done();
}

// The first message on topic within wall_seconds, or null.
template <class M>
typename M::ConstPtr waitFor(ros::NodeHandle& nh, const std::string& topic, double wall_seconds) {
  typename M::ConstPtr got;
  ros::Subscriber sub = nh.subscribe<M>(topic, 1, [&](const typename M::ConstPtr& m) { got = m; });
  spinUntil([&] { return static_cast<bool>(got); }, wall_seconds);
  return got;
}

// Every message on topic until n arrived or wall_seconds passed.
template <class M>
std::vector<typename M::ConstPtr> collect(ros::NodeHandle& nh, const std::string& topic, size_t n, double wall_seconds) {
  std::vector<typename M::ConstPtr> got;
  ros::Subscriber sub = nh.subscribe<M>(topic, 50, [&](const typename M::ConstPtr& m) { got.push_back(m); });
  spinUntil([&] { return got.size() >= n; }, wall_seconds);
  return got;
}

// A map as its readers see it: the last whole map on topic with every update on <topic>_updates written in
// (an update that does not fit is counted, not applied).
struct MapListener {
  MapListener(ros::NodeHandle& nh, const std::string& topic) {
    whole_sub = nh.subscribe<nav_msgs::OccupancyGrid>(topic, 1, [this](const nav_msgs::OccupancyGrid::ConstPtr& m) {
      map = *m, have = true, ++wholes;
    });
    update_sub = nh.subscribe<map_msgs::OccupancyGridUpdate>(
        topic + "_updates", 100, [this](const map_msgs::OccupancyGridUpdate::ConstPtr& u) { apply(*u); });
  }
  void apply(const map_msgs::OccupancyGridUpdate& u) {
    const bool fits = have && u.x + u.width <= map.info.width && u.y + u.height <= map.info.height &&
                      u.data.size() == static_cast<size_t>(u.width) * u.height;
    if (!fits) return (void)++misfits;
    for (uint32_t r = 0; r < u.height; ++r)
      std::copy_n(&u.data[r * u.width], u.width, &map.data[(u.y + r) * map.info.width + u.x]);
    ++updates;
  }
  nav_msgs::OccupancyGrid map;
  bool have = false;
  size_t wholes = 0, updates = 0, misfits = 0;
  ros::Subscriber whole_sub, update_sub;
};

}  // namespace fm_rostest
