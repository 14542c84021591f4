#pragma once
// A tracked base's two track speeds from a twist (REP-103: linear x forward, angular z counter-clockwise),
// and the cmd_vel relay that turns a stream of twists into track speeds for the firmware: the last twist is
// repeated at the relay's rate (the firmware stops tracks that are not refreshed), zero once it is stale.
#include <limits>
#include <optional>

#include "fleet_mapping/common/param_source.h"

namespace fleet_mapping {
namespace robot {

struct TrackSpeeds {
  double left = 0.0, right = 0.0;  // m/s
  double linear = 0.0, angular = 0.0;  // the twist they make (smaller than asked when scaled down)
};

// Track speeds for (linear m/s, angular rad/s); both scale down together (same curvature) when the faster
// one would exceed max_track_speed.
TrackSpeeds trackSpeeds(double linear, double angular, double track_width,
                        double max_track_speed = std::numeric_limits<double>::infinity());

struct CmdVelRelaySettings {
  double track_width = 0.4;      // m (the node reads the URDF)
  double max_track_speed = 0.5;  // m/s per track
  double timeout = 0.5;          // s: a twist older than this commands zero
  double rate_hz = 20.0;         // the node's tick rate: the last fresh twist is repeated this often
  void validate() const;
};

// max_track_speed, timeout and rate_hz (config/cmd_vel_tracks.yaml), validated; track_width stays (the URDF's).
CmdVelRelaySettings readCmdVelRelaySettings(const ParamSource& p, CmdVelRelaySettings s = {});

// Fed twists as they come, asked for a command at the relay's rate: the last twist's tracks while it is
// fresh, zero once (at the first tick after it went stale), then nothing until the next twist.
class CmdVelRelay {
 public:
  explicit CmdVelRelay(const CmdVelRelaySettings& settings);
  // false (and nothing kept) for a non-finite twist
  bool onTwist(double linear, double angular, double now);
  std::optional<TrackSpeeds> tick(double now);

 private:
  CmdVelRelaySettings s_;
  TrackSpeeds last_;
  double at_ = 0.0;
  bool pending_ = false;  // a twist (or the zero after it) still to be sent
};

}  // namespace robot
}  // namespace fleet_mapping
