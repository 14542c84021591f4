#pragma once
// The callback queue fleet_mapping's costmap layer plugins subscribe on. costmap_node spins ROS's global queue in
// the thread that updates the costmap, so by default (null) layers use that. costmap_2d updates its map in a thread
// of its own: its adapter layer sets a queue of its own while it creates the layer it wraps, and drains it in that
// thread, so a layer's data never changes under an update. One pointer for every library (inline: one instance).
#include <ros/callback_queue.h>

namespace fleet_mapping {
namespace ros_conv {

inline ros::CallbackQueue*& layerCallbackQueue() {
  static ros::CallbackQueue* queue = nullptr;
  return queue;
}

}  // namespace ros_conv
}  // namespace fleet_mapping
