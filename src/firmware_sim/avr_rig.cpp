#include "fleet_mapping/firmware_sim/avr_rig.h"

#include <avr_adc.h>
#include <avr_ioport.h>
#include <avr_uart.h>
#include <fcntl.h>
#include <pty.h>
#include <sim_avr.h>
#include <sim_elf.h>
#include <sim_time.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "fleet_mapping/common/settings_error.h"

namespace fleet_mapping {
namespace firmware_sim {
namespace {

// ATmega2560 data-space addresses of the registers the outputs are read from.
constexpr uint16_t kPortA = 0x22, kOcr1a = 0x88, kOcr1b = 0x8A, kOcr4a = 0xA8, kOcr4b = 0xAA, kOcr4c = 0xAC;
constexpr double kRcFrameSeconds = 0.020;  // a receiver repeats its pulses at 50 Hz

}  // namespace

void AvrRigSettings::validate() const {
  require(!elf.empty(), "elf", "the firmware ELF is needed");
  require(frequency > 0, "frequency", "must be > 0 Hz");
  require(real_time_factor >= 0.0, "real_time_factor", "must be >= 0 (0: as fast as it goes)");
  require(bootloader_s >= 0.0, "bootloader_s", "must be >= 0 s");
}

struct AvrRig::Impl {
  AvrRig* self = nullptr;
  AvrRigSettings s;
  avr_t* avr = nullptr;
  std::thread thread;
  std::atomic<bool> running{false};
  mutable std::mutex m;
  std::deque<uint8_t> to_avr, from_avr;  // the in-memory line
  double held_s = 0.0, hold_until_s = 0.0;  // simulated seconds spent in the bootloader; when it ends
  bool reset_wanted = false;
  bool xon = true;
  int master = -1;
  std::string pty_name;
  bool pty_wanted = false;
  LineCounters count;
  double amps[2] = {0.0, 0.0};
  uint16_t rc_us[6] = {0};
  bool button = false, inputs_dirty = true;

  static void onUartOut(avr_irq_t*, uint32_t value, void* param) { static_cast<Impl*>(param)->fromAvr(static_cast<uint8_t>(value)); }
  static void onXon(avr_irq_t*, uint32_t, void* param) { static_cast<Impl*>(param)->xon = true; }
  static void onXoff(avr_irq_t*, uint32_t, void* param) { static_cast<Impl*>(param)->xon = false; }

  // The n-th byte one way: every corrupt_every-th gets one bit flipped (a different bit each time).
  void corrupt(uint8_t& b, uint64_t n) {
    const unsigned every = self->corrupt_every_.load();
    if (every && n % every == 0) b ^= static_cast<uint8_t>(1u << (n / every % 8)), ++count.corrupted;
  }

  void fromAvr(uint8_t b) {
    std::lock_guard<std::mutex> lock(m);
    corrupt(b, ++count.from_avr);
    if (master >= 0) {
      if (::write(master, &b, 1) != 1) ++count.dropped;
    } else if (!pty_wanted) {
      from_avr.push_back(b);
    } else {
      ++count.dropped;  // the pty is gone: the byte falls off the line
    }
  }

  void openPty() {
    int slave = -1;
    char name[128];
    if (openpty(&master, &slave, name, nullptr, nullptr) != 0) throw std::runtime_error("openpty failed");
    termios t{};
    tcgetattr(slave, &t);
    cfmakeraw(&t);
    tcsetattr(slave, TCSANOW, &t);
    ::close(slave);  // the bridge opens it by name; the master keeps the pty alive
    fcntl(master, F_SETFL, fcntl(master, F_GETFL) | O_NONBLOCK);
    pty_name = name;
    ::unlink(s.pty_link.c_str());
    if (::symlink(name, s.pty_link.c_str()) != 0) throw std::runtime_error("cannot link " + s.pty_link + " to " + name);
  }

  void closePty() {
    if (master >= 0) ::close(master), master = -1;
    ::unlink(s.pty_link.c_str());
  }

  // Host bytes into the UART while its FIFO has room; every n-th one with a bit flipped.
  void feedUart() {
    std::lock_guard<std::mutex> lock(m);
    if (master >= 0) {
      uint8_t buf[64];
      const ssize_t n = ::read(master, buf, sizeof buf);
      for (ssize_t i = 0; i < n; ++i) to_avr.push_back(buf[i]);
    }
    avr_irq_t* in = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
    if (simNow() < hold_until_s) to_avr.clear();  // the bootloader ignores it
    while (xon && !to_avr.empty()) {
      uint8_t b = to_avr.front();
      to_avr.pop_front();
      corrupt(b, ++count.to_avr);
      count.last_to_avr_s = simNow();  // the clock stopped_since uses (bootloader time included)
      avr_raise_irq(in, b);
    }
  }

  void applyInputs() {
    std::lock_guard<std::mutex> lock(m);
    if (!inputs_dirty) return;
    inputs_dirty = false;
    for (int side = 0; side < 2; ++side) {
      const double volts = s.zero_current_volts + amps[side] / s.amps_per_volt;
      avr_raise_irq(avr_io_getirq(avr, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC0 + side), static_cast<uint32_t>(volts * 1000.0));
    }
    avr_raise_irq(avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('G'), 5), button ? 0 : 1);  // to ground when pressed
  }

  // The receiver's channel ch on the firmware's INTch pin: PD0..PD3, PE4, PE5.
  static avr_irq_t* rcPin(avr_t* avr, int ch) {
    return ch < 4 ? avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('D'), ch) : avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('E'), ch);
  }

  // R/C: every 20 ms each channel with a width goes high, and low again that many microseconds later.
  static avr_cycle_count_t rcFrame(avr_t* avr, avr_cycle_count_t when, void* param) {
    Impl* impl = static_cast<Impl*>(param);
    uint16_t us[6];
    {
      std::lock_guard<std::mutex> lock(impl->m);
      for (int ch = 0; ch < 6; ++ch) us[ch] = impl->rc_us[ch];
    }
    for (int ch = 0; ch < 6; ++ch) {
      if (!us[ch]) continue;
      avr_raise_irq(rcPin(avr, ch), 1);
      avr_cycle_timer_register_usec(avr, us[ch], &Impl::rcFall, &impl->fall_param[ch]);
    }
    return when + avr_usec_to_cycles(avr, static_cast<uint32_t>(kRcFrameSeconds * 1e6));
  }
  struct FallParam {
    Impl* impl;
    int channel;
  } fall_param[6];
  static avr_cycle_count_t rcFall(avr_t* avr, avr_cycle_count_t, void* param) {
    avr_raise_irq(rcPin(avr, static_cast<FallParam*>(param)->channel), 0);
    return 0;
  }

  // Keeps the simulated time at which both motors last came to rest (-1 while either turns), to the slice.
  std::atomic<double> stopped_since{0.0};
  void noteStop(double sim) {
    const bool still = avr->data[kOcr1a] == 0 && avr->data[kOcr1b] == 0;
    if (!still) stopped_since.store(-1.0);
    else if (stopped_since.load() < 0.0) stopped_since.store(sim);
  }

  double simNow() const { return static_cast<double>(avr->cycle) / s.frequency + held_s; }
  bool takeReset() {
    std::lock_guard<std::mutex> lock(m);
    const bool r = reset_wanted;
    reset_wanted = false;
    return r;
  }

  // Runs the AVR in 1 ms slices, sleeping to keep to real_time_factor.
  void run() {
    const auto wall0 = std::chrono::steady_clock::now();
    const avr_cycle_count_t slice = s.frequency / 1000;
    while (running.load()) {
      feedUart();
      applyInputs();
      if (takeReset()) avr_reset(avr), hold_until_s = simNow() + s.bootloader_s;
      if (simNow() < hold_until_s) {
        held_s += 0.001;  // in the bootloader: time passes, the firmware does not run
      } else {
        const avr_cycle_count_t end = avr->cycle + slice;
        while (avr->cycle < end) {
          const int state = avr_run(avr);
          if (state == cpu_Done || state == cpu_Crashed) return (void)std::fprintf(stderr, "avr_rig: the AVR stopped (%d)\n", state);
        }
      }
      const double sim = simNow();
      self->sim_seconds_.store(sim);
      noteStop(sim);
      if (s.real_time_factor > 0.0)
        std::this_thread::sleep_until(wall0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                  std::chrono::duration<double>(sim / s.real_time_factor)));
    }
  }
};

AvrRig::AvrRig(const AvrRigSettings& s) : impl_(new Impl) {
  s.validate();
  Impl& i = *impl_;
  i.self = this, i.s = s;
  elf_firmware_t f{};
  if (elf_read_firmware(s.elf.c_str(), &f) != 0) throw std::runtime_error("cannot read the firmware " + s.elf);
  i.avr = avr_make_mcu_by_name(s.mcu.c_str());
  if (!i.avr) throw std::runtime_error("simavr knows no MCU " + s.mcu);
  avr_init(i.avr);
  i.avr->frequency = s.frequency;
  i.avr->vcc = i.avr->avcc = i.avr->aref = 5000;
  avr_load_firmware(i.avr, &f);
  uint32_t flags = 0;  // no echo of the UART on the console
  avr_ioctl(i.avr, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
  flags &= ~AVR_UART_FLAG_STDIO;
  avr_ioctl(i.avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
  avr_irq_register_notify(avr_io_getirq(i.avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT), &Impl::onUartOut, &i);
  avr_irq_register_notify(avr_io_getirq(i.avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XON), &Impl::onXon, &i);
  avr_irq_register_notify(avr_io_getirq(i.avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XOFF), &Impl::onXoff, &i);
  for (int ch = 0; ch < 6; ++ch) i.fall_param[ch] = {&i, ch};
  avr_cycle_timer_register_usec(i.avr, 1000, &Impl::rcFrame, &i);
  i.pty_wanted = !s.pty_link.empty();
  if (i.pty_wanted) i.openPty();
}

AvrRig::~AvrRig() {
  impl_->running.store(false);
  if (impl_->thread.joinable()) impl_->thread.join();
  impl_->closePty();
  avr_terminate(impl_->avr);
}

void AvrRig::start() {
  impl_->hold_until_s = impl_->s.bootloader_s;
  impl_->running.store(true);
  impl_->thread = std::thread([this] { impl_->run(); });
}

void AvrRig::sendToAvr(const uint8_t* data, size_t n) {
  std::lock_guard<std::mutex> lock(impl_->m);
  impl_->to_avr.insert(impl_->to_avr.end(), data, data + n);
}

std::vector<uint8_t> AvrRig::takeFromAvr() {
  std::lock_guard<std::mutex> lock(impl_->m);
  std::vector<uint8_t> out(impl_->from_avr.begin(), impl_->from_avr.end());
  impl_->from_avr.clear();
  return out;
}

void AvrRig::resetDevice() {
  std::lock_guard<std::mutex> lock(impl_->m);
  impl_->reset_wanted = true;
}

void AvrRig::dropPty() {
  std::lock_guard<std::mutex> lock(impl_->m);
  impl_->closePty();
}

void AvrRig::restorePty() {
  std::lock_guard<std::mutex> lock(impl_->m);
  if (impl_->pty_wanted && impl_->master < 0) impl_->openPty();
}

std::string AvrRig::ptyName() const {
  std::lock_guard<std::mutex> lock(impl_->m);
  return impl_->pty_name;
}

void AvrRig::setCurrent(int side, double amps) {
  std::lock_guard<std::mutex> lock(impl_->m);
  impl_->amps[side & 1] = amps, impl_->inputs_dirty = true;
}

void AvrRig::setRcPulse(int channel, uint16_t microseconds) {
  std::lock_guard<std::mutex> lock(impl_->m);
  if (channel >= 0 && channel < 6) impl_->rc_us[channel] = microseconds;
}

void AvrRig::setButton(bool down) {
  std::lock_guard<std::mutex> lock(impl_->m);
  impl_->button = down, impl_->inputs_dirty = true;
}

RigOutputs AvrRig::outputs() const {
  const uint8_t* d = impl_->avr->data;  // read without a lock: single bytes, a frame late at worst
  RigOutputs o;
  o.duty[0] = d[kOcr1a] / 255.0 * ((d[kPortA] & 0x01) ? -1.0 : 1.0);
  o.duty[1] = d[kOcr1b] / 255.0 * ((d[kPortA] & 0x02) ? -1.0 : 1.0);
  o.led[0] = d[kOcr4a], o.led[1] = d[kOcr4b], o.led[2] = d[kOcr4c];
  o.stopped_since_s = impl_->stopped_since.load();
  return o;
}

LineCounters AvrRig::counters() const {
  std::lock_guard<std::mutex> lock(impl_->m);
  return impl_->count;
}

}  // namespace firmware_sim
}  // namespace fleet_mapping
