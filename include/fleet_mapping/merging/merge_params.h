#pragma once
// Reads the merger's settings from any ParamSource (config/merger.yaml holds the defaults users edit).
#include <optional>
#include <string>

#include "fleet_mapping/common/param_source.h"
#include "fleet_mapping/common/pose2d.h"
#include "fleet_mapping/merging/merge_settings.h"

namespace fleet_mapping {
namespace merging {

// The node's own settings besides the algorithm's.
struct MergeNodeSettings {
  std::string map_topic_pattern = "/<robot>/map";  // <robot>: one namespace level, the robot's name
  std::string world_frame = "map";                 // the merged map's frame
  std::string reference_robot;                     // its map frame is the world frame; "": the first found
  bool known_init_poses = false;                   // true: initial_poses/<robot> place the maps, no estimation
  double discovery_rate = 0.5, estimation_rate = 0.5, merging_rate = 1.0, tf_rate = 10.0;  // Hz
  void validate() const;
};

MergeSettings readMergeSettings(const ParamSource& p);          // validates; throws SettingsError
MergeNodeSettings readMergeNodeSettings(const ParamSource& p);  // validates; throws SettingsError
// initial_poses/<robot>: [x m, y m, yaw rad], the robot's map frame in the world frame; nullopt when absent.
std::optional<Pose2D> readInitialPose(const ParamSource& p, const std::string& robot);

}  // namespace merging
}  // namespace fleet_mapping
