#pragma once
// The real firmware binary (firmware/, an ELF for the ATmega2560) running in simavr, paced to real time in a
// thread of its own: its UART on a pty (or on in-memory queues), current sensors fed as ADC voltages, R/C
// receiver pulses on its pins, the button, and its motor PWM/direction and LED outputs read back. For
// firmware-in-the-loop runs and tests: line faults (corrupt bytes, the pty vanishing) on demand.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace fleet_mapping {
namespace firmware_sim {

struct AvrRigSettings {
  std::string elf;                  // the firmware
  std::string mcu = "atmega2560";
  uint32_t frequency = 16000000;    // Hz
  double real_time_factor = 1.0;    // simulated seconds per wall second; 0: as fast as it goes
  std::string pty_link;             // a symlink to the UART's pty for the bridge; empty: in-memory line
  double amps_per_volt = 1.0 / 0.185, zero_current_volts = 2.5;  // ACS712-05B, as the firmware reads it
  double bootloader_s = 0.0;        // at start and after resetDevice(): held this long (simulated), bytes to it lost
                                    // (an Arduino Mega resets when its port opens and waits 1-2 s in its bootloader)
  void validate() const;            // throws SettingsError naming the field
};

struct RigOutputs {
  double duty[2] = {0.0, 0.0};  // left, right: -1..1 (the timer's compare value over 255, sign by direction pin)
  uint8_t led[3] = {0, 0, 0};
  double stopped_since_s = 0.0;  // simulated time both motors came to rest, to 1 ms; -1 while either turns
};

struct LineCounters {
  uint64_t to_avr = 0, from_avr = 0, corrupted = 0, dropped = 0;  // bytes
  double last_to_avr_s = 0.0;  // simulated time of the last byte from the host
};

class AvrRig {
 public:
  explicit AvrRig(const AvrRigSettings& s);  // loads the ELF (throws std::runtime_error when it cannot)
  ~AvrRig();                                 // stops the thread
  void start();

  // The line, when there is no pty: bytes as the wire carries them.
  void sendToAvr(const uint8_t* data, size_t n);
  std::vector<uint8_t> takeFromAvr();
  // Line faults: flip one bit in every n-th byte each way (0: none); the pty vanishes / comes back.
  void corruptEvery(unsigned n) { corrupt_every_ = n; }
  void dropPty();
  void restorePty();
  void resetDevice();  // a reset (the port stays open): the bootloader's wait, then the firmware from the start
  std::string ptyName() const;  // the pty's own name (the link points at it)

  // The world the firmware senses.
  void setCurrent(int side, double amps);
  void setRcPulse(int channel, uint16_t microseconds);  // 0: that channel sends no pulses
  void setButton(bool down);

  RigOutputs outputs() const;
  double simulatedSeconds() const { return sim_seconds_.load(); }
  LineCounters counters() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::atomic<unsigned> corrupt_every_{0};
  std::atomic<double> sim_seconds_{0.0};
};

}  // namespace firmware_sim
}  // namespace fleet_mapping
