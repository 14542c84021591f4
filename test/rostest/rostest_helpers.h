#pragma once
// Waiting on topics by the wall clock: under /use_sim_time, ros::Time stands still until /clock runs,
// so time limits here are wall seconds.
#include <ros/ros.h>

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

}  // namespace fm_rostest
