#pragma once
// A node's main: ros::init, the node built from its namespace and private handles, then run (ros::spin unless
// given) until shutdown. A node that refuses its settings ends the process with the reason, on ROS_FATAL and
// stderr, and exit code 1.
#include <ros/ros.h>

#include <cstdio>
#include <exception>

namespace fleet_mapping {
namespace ros_conv {

template <class Node, class Run>
int runNode(int argc, char** argv, const char* name, Run run) {
  ros::init(argc, argv, name);
  try {
    Node node(ros::NodeHandle(), ros::NodeHandle("~"));
    run(node);
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", name, e.what());
    std::fprintf(stderr, "%s: %s\n", name, e.what());
    return 1;
  }
  return 0;
}

template <class Node>
int runNode(int argc, char** argv, const char* name) {
  return runNode<Node>(argc, argv, name, [](Node&) { ros::spin(); });
}

}  // namespace ros_conv
}  // namespace fleet_mapping
