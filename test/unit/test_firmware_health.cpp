// The firmware's state summed up for /diagnostics: stale without data, an over-current trip an error, a lost R/C
// signal, a high current or a watchdog start a warning, a robot waiting for speed commands idle and fine.
#include <gtest/gtest.h>

#include "fleet_mapping/common/settings_error.h"
#include "fleet_mapping/serial_bridge/firmware_health.h"

namespace sb = fleet_mapping::serial_bridge;

namespace {

sb::FirmwareState fresh(const std::string& status, double amps = 0.5, const std::string& reset = "power-on") {
  sb::FirmwareState s;
  s.status = status, s.current_left = amps, s.current_right = -amps, s.mode = 0, s.reset_cause = reset;
  s.last_update_s = 10.0;
  return s;
}

}  // namespace

TEST(FirmwareHealth, LevelsFollowTheFirmwaresState) {
  const sb::HealthSettings s;
  EXPECT_EQ(sb::summarise(sb::FirmwareState{}, 10.0, s).level, sb::HealthLevel::Stale);
  EXPECT_EQ(sb::summarise(fresh("ok"), 13.0, s).level, sb::HealthLevel::Stale) << "3 s without data";
  EXPECT_EQ(sb::summarise(fresh("ok"), 10.5, s).level, sb::HealthLevel::Ok);
  EXPECT_EQ(sb::summarise(fresh("failsafe: over-current"), 10.5, s).level, sb::HealthLevel::Error);
  EXPECT_EQ(sb::summarise(fresh("failsafe: no R/C signal"), 10.5, s).level, sb::HealthLevel::Warn);
  EXPECT_EQ(sb::summarise(fresh("ok", -3.5), 10.5, s).level, sb::HealthLevel::Warn) << "3.5 A either way";
  EXPECT_EQ(sb::summarise(fresh("ok", 0.5, "watchdog"), 10.5, s).level, sb::HealthLevel::Warn);
  const sb::Health idle = sb::summarise(fresh("failsafe: no speed command"), 10.5, s);
  EXPECT_EQ(idle.level, sb::HealthLevel::Ok);
  EXPECT_NE(idle.message.find("idle"), std::string::npos) << idle.message;
}

TEST(FirmwareHealth, BadSettingsAreRefused) {
  sb::HealthSettings s;
  s.stale_s = 0.0;
  EXPECT_THROW(s.validate(), fleet_mapping::SettingsError);
}
