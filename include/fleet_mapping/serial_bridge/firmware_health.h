#pragma once
// The firmware's state as the robot's operator should see it on /diagnostics: currents, mode and fail-safe
// status summed up in one level and message, ROS-free (firmware_monitor_node feeds it the firmware's topics).
#include <string>

namespace fleet_mapping {
namespace serial_bridge {

struct FirmwareState {
  double current_left = 0.0, current_right = 0.0;  // A
  int mode = -1;                                   // robot/mode/state without the headless bit; -1: none yet
  bool headless = false;
  std::string status, reset_cause;                 // robot/status, robot/reset_cause
  double last_update_s = -1.0;                     // when any of them last came; < 0: never
};

struct HealthSettings {
  double warn_amps = 3.0;  // a track's current this high is worth a warning (the firmware trips at 4 A)
  double stale_s = 2.0;    // nothing from the firmware for this long: stale
  void validate() const;   // throws SettingsError
};

enum class HealthLevel { Ok = 0, Warn = 1, Error = 2, Stale = 3 };  // diagnostic_msgs' levels

struct Health {
  HealthLevel level = HealthLevel::Ok;
  std::string message;
};

// Stale without data; error on an over-current trip; warnings for a lost R/C signal, a high current, or a last
// start by the watchdog or a brown-out; a robot stopped only for want of speed commands is idle, not at fault.
Health summarise(const FirmwareState& s, double now_s, const HealthSettings& settings);

std::string modeName(int mode);  // auto (ROS drives), manual (R/C), stopped; unknown for others

}  // namespace serial_bridge
}  // namespace fleet_mapping
