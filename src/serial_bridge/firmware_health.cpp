#include "fleet_mapping/serial_bridge/firmware_health.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace serial_bridge {
namespace {

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

std::string fixed1(double v, const char* unit) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f %s", v, unit);
  return b;
}

}  // namespace

void HealthSettings::validate() const {
  require(warn_amps > 0.0, "warn_amps", "must be > 0 A");
  require(stale_s > 0.0, "stale_s", "must be > 0 s");
}

std::string modeName(int mode) {
  if (mode == 0) return "auto (ROS drives)";
  if (mode == 1) return "manual (R/C drives)";
  if (mode == 2) return "stopped";
  return "unknown";
}

Health summarise(const FirmwareState& s, double now_s, const HealthSettings& settings) {
  if (s.last_update_s < 0.0) return {HealthLevel::Stale, "nothing from the firmware yet"};
  if (now_s - s.last_update_s > settings.stale_s) return {HealthLevel::Stale, "nothing from the firmware for " + fixed1(now_s - s.last_update_s, "s")};
  if (startsWith(s.status, "failsafe: over-current")) return {HealthLevel::Error, "motors stopped: over-current"};
  if (startsWith(s.status, "failsafe: no R/C")) return {HealthLevel::Warn, "motors stopped: no R/C signal"};
  const double peak = std::max(std::abs(s.current_left), std::abs(s.current_right));
  if (peak >= settings.warn_amps) return {HealthLevel::Warn, "high motor current: " + fixed1(peak, "A")};
  if (s.reset_cause == "watchdog" || s.reset_cause == "brown-out") return {HealthLevel::Warn, "last start: " + s.reset_cause};
  if (startsWith(s.status, "failsafe: no speed command")) return {HealthLevel::Ok, "idle: no speed commands"};
  if (s.status == "stopped") return {HealthLevel::Ok, "stopped by its mode"};
  return {HealthLevel::Ok, "driving, " + modeName(s.mode)};
}

}  // namespace serial_bridge
}  // namespace fleet_mapping
