#include "fleet_mapping/robot/track_command.h"

#include <algorithm>
#include <cmath>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace robot {

TrackSpeeds trackSpeeds(double linear, double angular, double track_width, double max_track_speed) {
  TrackSpeeds t;
  t.linear = linear, t.angular = angular;
  t.left = linear - 0.5 * track_width * angular;
  t.right = linear + 0.5 * track_width * angular;
  const double peak = std::max(std::abs(t.left), std::abs(t.right));
  if (peak > max_track_speed) {
    const double k = max_track_speed / peak;
    t.left *= k, t.right *= k, t.linear *= k, t.angular *= k;
  }
  return t;
}

void CmdVelRelaySettings::validate() const {
  require(track_width > 0.0 && std::isfinite(track_width), "track_width", "must be > 0");
  require(max_track_speed > 0.0, "max_track_speed", "must be > 0");
  require(timeout > 0.0, "timeout", "must be > 0");
  require(rate_hz > 0.0, "rate_hz", "must be > 0");
}

CmdVelRelaySettings readCmdVelRelaySettings(const ParamSource& p, CmdVelRelaySettings s) {
  p.read("max_track_speed", s.max_track_speed);
  p.read("timeout", s.timeout);
  p.read("rate_hz", s.rate_hz);
  s.validate();
  return s;
}

CmdVelRelay::CmdVelRelay(const CmdVelRelaySettings& settings) : s_(settings) { s_.validate(); }

bool CmdVelRelay::onTwist(double linear, double angular, double now) {
  if (!std::isfinite(linear) || !std::isfinite(angular)) return false;
  last_ = trackSpeeds(linear, angular, s_.track_width, s_.max_track_speed);
  at_ = now, pending_ = true;
  return true;
}

std::optional<TrackSpeeds> CmdVelRelay::tick(double now) {
  if (!pending_) return std::nullopt;
  if (now - at_ <= s_.timeout) return last_;
  pending_ = false;  // stale: stop once, then leave the tracks to whoever else drives them
  return TrackSpeeds{};
}

}  // namespace robot
}  // namespace fleet_mapping
