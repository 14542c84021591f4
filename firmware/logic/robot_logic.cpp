#include "robot_logic.h"

#include <string.h>

namespace firmware {
namespace {

float clamp(float v, float lo, float hi) { return v < lo ? lo : (v > hi ? hi : v); }

// ms since at; 0 for a time after now (an R/C edge between reading the clock and its timestamps).
uint32_t age(uint32_t now, uint32_t at) { return static_cast<int32_t>(now - at) > 0 ? now - at : 0; }

float magnitude(float v) { return v < 0.0f ? -v : v; }

// An R/C pulse as -1..1 about the centre, zero inside the deadband.
float stick(uint16_t us, const Settings& s) {
  const int32_t off = static_cast<int32_t>(us) - s.rc_centre_us;
  if (off > -static_cast<int32_t>(s.rc_deadband_us) && off < static_cast<int32_t>(s.rc_deadband_us)) return 0.0f;
  return clamp(static_cast<float>(off) / s.rc_span_us, -1.0f, 1.0f);
}

}  // namespace

void RobotLogic::onSpeed(Side side, float metres_per_second, uint32_t now_ms) {
  if (!(metres_per_second == metres_per_second)) return;  // NaN: ignored, the timeout still runs
  speed_[side] = metres_per_second, speed_at_[side] = now_ms, speed_seen_ = true;
}

void RobotLogic::onCap(float cap) {
  if (cap == cap) cap_ = clamp(cap, 0.0f, 1.0f);
}

void RobotLogic::onMode(uint8_t mode) {
  if (!headless_ && mode <= kModeStopped) mode_ = static_cast<Mode>(mode);
}

bool RobotLogic::setParameter(const char* name, float value) {
  if (!(value == value)) return false;
  if (strcmp(name, "speed_timeout_ms") == 0) return s_.speed_timeout_ms = static_cast<uint16_t>(clamp(value, 50, 250)), true;
  if (strcmp(name, "over_current_amps") == 0) return s_.over_current_amps = clamp(value, 0.5f, kSensorRangeAmps), true;
  if (strcmp(name, "rc_timeout_ms") == 0) return s_.rc_timeout_ms = static_cast<uint16_t>(clamp(value, 20, 1000)), true;
  return false;
}

void RobotLogic::onLed(uint8_t colour, uint8_t brightness) {
  if (colour < 3) led_[colour] = brightness, led_set_ = true;
}

// Debounced presses: in the boot window one enters headless mode; in headless mode each cycles the mode.
void RobotLogic::readButton(const Inputs& in) {
  if (in.button_down != button_was_down_) button_was_down_ = in.button_down, button_changed_ms_ = in.now_ms;
  if (in.now_ms - button_changed_ms_ < s_.debounce_ms || in.button_down == button_state_) return;
  button_state_ = in.button_down;
  if (!button_state_) return;  // act on the press, not the release
  if (!headless_ && in.now_ms <= s_.boot_window_ms) {
    headless_ = true, mode_ = kModeManual;
  } else if (headless_) {
    mode_ = mode_ == kModeManual ? kModeStopped : kModeManual;
  }
}

bool RobotLogic::rcValid(const Inputs& in) const {
  const uint8_t channels[2] = {s_.rc_throttle, s_.rc_steering};
  for (uint8_t ch : channels) {
    if (in.rc_us[ch] < s_.rc_min_us || in.rc_us[ch] > s_.rc_max_us) return false;
    if (age(in.now_ms, in.rc_at_ms[ch]) > s_.rc_timeout_ms) return false;
  }
  return true;
}

// First-order low pass over current_filter_ms (the first sample taken as it is).
void RobotLogic::filterCurrents(const Inputs& in) {
  const uint32_t dt = amps_seen_ ? age(in.now_ms, amps_at_ms_) : 0;
  if (amps_seen_ && dt == 0) return;  // many ticks a millisecond: once per ms
  const float k = amps_seen_ ? static_cast<float>(dt) / (static_cast<float>(s_.current_filter_ms) + dt) : 1.0f;
  for (uint8_t side = 0; side < 2; ++side) amps_[side] += k * (in.current_amps[side] - amps_[side]);
  amps_at_ms_ = in.now_ms, amps_seen_ = true;
}

// Either motor's filtered current above the limit for over_current_ms trips both for over_current_hold_ms.
bool RobotLogic::overCurrent(const Inputs& in) {
  filterCurrents(in);
  const bool high = magnitude(amps_[kLeft]) > s_.over_current_amps || magnitude(amps_[kRight]) > s_.over_current_amps;
  if (!high) over_ = false;
  else if (!over_) over_ = true, over_since_ms_ = in.now_ms;
  if (over_ && in.now_ms - over_since_ms_ >= s_.over_current_ms) tripped_ = true, over_until_ms_ = in.now_ms + s_.over_current_hold_ms;
  if (tripped_ && !over_ && static_cast<int32_t>(in.now_ms - over_until_ms_) >= 0) tripped_ = false;
  return tripped_;
}

int16_t RobotLogic::capped(float fraction) const {
  return static_cast<int16_t>(clamp(fraction, -cap_, cap_) * 255.0f);
}

void RobotLogic::rcDuty(const Inputs& in, int16_t duty[2]) const {
  const float throttle = stick(in.rc_us[s_.rc_throttle], s_), steering = stick(in.rc_us[s_.rc_steering], s_);
  duty[kLeft] = capped(clamp(throttle + steering, -1.0f, 1.0f));
  duty[kRight] = capped(clamp(throttle - steering, -1.0f, 1.0f));
}

void RobotLogic::autoDuty(const Inputs&, int16_t duty[2]) const {
  for (uint8_t side = 0; side < 2; ++side) duty[side] = capped(speed_[side] / s_.max_track_speed);
}

void RobotLogic::drive(const Inputs& in, Outputs& out) {
  const bool rc_drives = mode_ == kModeManual ||
                         (mode_ == kModeAuto && rcValid(in) && in.rc_us[s_.rc_override] >= s_.rc_override_us &&
                          age(in.now_ms, in.rc_at_ms[s_.rc_override]) <= s_.rc_timeout_ms);
  rc_driving_ = rc_drives;
  if (overCurrent(in)) return (void)(out.status = "failsafe: over-current");
  if (mode_ == kModeStopped) return (void)(out.status = "stopped");
  if (rc_drives) {
    if (!rcValid(in)) return (void)(out.status = "failsafe: no R/C signal");
    return rcDuty(in, out.duty);
  }
  const uint32_t older = speed_at_[kLeft] < speed_at_[kRight] ? speed_at_[kLeft] : speed_at_[kRight];
  if (!speed_seen_ || age(in.now_ms, older) > s_.speed_timeout_ms) return (void)(out.status = "failsafe: no speed command");
  autoDuty(in, out.duty);
}

// Set colours when the link set any; else the state: green driving, blue R/C, red stopped by a fail-safe.
void RobotLogic::showLeds(Outputs& out) const {
  for (uint8_t c = 0; c < 3; ++c) out.led[c] = led_set_ ? led_[c] : 0;
  if (led_set_) return;
  const bool stopped = out.duty[kLeft] == 0 && out.duty[kRight] == 0 && out.status[0] != 'o';
  out.led[stopped ? 0 : (rc_driving_ ? 2 : 1)] = 255;
}

Outputs RobotLogic::tick(const Inputs& in) {
  readButton(in);
  Outputs out;
  drive(in, out);
  out.mode = mode_, out.headless = headless_;
  showLeds(out);
  return out;
}

}  // namespace firmware
