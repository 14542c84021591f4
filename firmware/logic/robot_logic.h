// The firmware's behaviour without its hardware: modes, R/C and ROS driving, motor cap, LEDs and fail-safes,
// as one tick from plain inputs to plain outputs. Builds with avr-g++ (no standard library, no heap, no
// exceptions) and on the laptop for the gtests.
#ifndef FIRMWARE_ROBOT_LOGIC_H
#define FIRMWARE_ROBOT_LOGIC_H

#include <stdint.h>

namespace firmware {

enum Mode : uint8_t { kModeAuto = 0, kModeManual = 1, kModeStopped = 2 };  // ROS drives / R/C drives / held
enum Side : uint8_t { kLeft = 0, kRight = 1 };
constexpr uint8_t kRcChannels = 6;
constexpr float kSensorRangeAmps = 5.0f;  // the ACS712-05B current sensors: +-5 A (185 mV/A)

struct Settings {
  uint16_t speed_timeout_ms = 200;      // auto: no speed command for this long stops the motors (ROS sends at 10-20 Hz)
  float max_track_speed = 0.5f;         // m/s at full PWM
  float default_cap = 1.0f;             // motor cap (0..1 of full PWM) until /robot/motor/cap sets one
  float over_current_amps = 4.0f;       // either motor above this (low-passed over current_filter_ms) ...
  uint16_t over_current_ms = 50;        // ... this long stops both ...
  uint16_t current_filter_ms = 20;      // the currents' low-pass time constant: one noisy sample neither trips nor resets
  uint16_t over_current_hold_ms = 1000; // ... for this long
  uint16_t rc_timeout_ms = 100;         // R/C driving: no valid pulse for this long stops the motors
  uint16_t rc_min_us = 900, rc_max_us = 2100;  // a valid pulse's width
  uint16_t rc_centre_us = 1500, rc_span_us = 500, rc_deadband_us = 25;
  uint8_t rc_throttle = 0, rc_steering = 1;    // channels
  uint8_t rc_override = 4;              // auto: this channel above rc_override_us hands driving to the R/C
  uint16_t rc_override_us = 1700;
  uint16_t boot_window_ms = 2000;       // a button press this soon after boot enters headless mode
  uint16_t debounce_ms = 30;
};

struct Inputs {
  uint32_t now_ms = 0;
  float current_amps[2] = {0.0f, 0.0f};   // left, right
  uint16_t rc_us[kRcChannels] = {0};      // last pulse width per channel
  uint32_t rc_at_ms[kRcChannels] = {0};   // when it was measured
  bool button_down = false;
};

struct Outputs {
  int16_t duty[2] = {0, 0};        // left, right: -255..255 (sign = direction)
  uint8_t led[3] = {0, 0, 0};      // red, green, blue
  Mode mode = kModeAuto;
  bool headless = false;
  const char* status = "ok";       // why the motors are stopped, when they are
};

class RobotLogic {
 public:
  explicit RobotLogic(const Settings& s = Settings()) : s_(s), cap_(s.default_cap) {}

  // From the serial link (the ROS topics).
  void onSpeed(Side side, float metres_per_second, uint32_t now_ms);
  void onCap(float cap);                            // clamped to 0..1
  void onMode(uint8_t mode);                        // ignored in headless mode
  void onLed(uint8_t colour, uint8_t brightness);   // 0 red, 1 green, 2 blue; once set, the LEDs stop showing the state
  // A setting from the host (rosserial parameters): speed_timeout_ms (50..250), over_current_amps (0.5 .. the
  // sensors' 5 A), rc_timeout_ms (20..1000). False for another name; out-of-range values are clamped.
  bool setParameter(const char* name, float value);
  // One control step: the outputs for these inputs.
  Outputs tick(const Inputs& in);

  const Settings& settings() const { return s_; }

 private:
  void readButton(const Inputs& in);
  bool rcValid(const Inputs& in) const;
  bool overCurrent(const Inputs& in);
  void filterCurrents(const Inputs& in);
  void drive(const Inputs& in, Outputs& out);
  void rcDuty(const Inputs& in, int16_t duty[2]) const;
  void autoDuty(const Inputs& in, int16_t duty[2]) const;
  int16_t capped(float fraction) const;
  void showLeds(Outputs& out) const;

  Settings s_;
  float cap_;
  float speed_[2] = {0.0f, 0.0f};
  uint32_t speed_at_[2] = {0, 0};
  bool speed_seen_ = false;
  Mode mode_ = kModeAuto;
  bool headless_ = false;
  bool button_was_down_ = false;
  uint32_t button_changed_ms_ = 0;
  bool button_state_ = false;
  uint32_t over_since_ms_ = 0, over_until_ms_ = 0;
  float amps_[2] = {0.0f, 0.0f};  // low-passed currents
  uint32_t amps_at_ms_ = 0;
  bool amps_seen_ = false;
  bool over_ = false, tripped_ = false;
  bool rc_driving_ = false;
  uint8_t led_[3] = {0, 0, 0};
  bool led_set_ = false;
};

}  // namespace firmware

#endif
