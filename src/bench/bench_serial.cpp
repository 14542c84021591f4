// The serial link with the real firmware in simavr (no arguments): for each line speed, the time from
// opening the pty to the device's first answer (a TopicInfo) and to the whole topic negotiation, and the round trip of a 1-byte
// message (robot/ping -> robot/pong, through the bridge's core: RosserialPort) over 300
// pings, median / p95 / max; the wire time of the two 9-byte frames is printed as the floor in the same run. And
// the first answer when the device sits 1.5 s in its bootloader after the port opens (an Arduino Mega's reset):
// the host's first topic request is lost and asked again. Last, 60 s served by a host with rosserial_server's sync
// rule (a device silent on time requests for 5 s is dropped and negotiated again) and with rosserial_python's (15 s),
// a ping every 100 ms: sessions lost and pings lost. And the pty unplugged for 1 s, 5 times, while the host sends
// a speed at 100 Hz (retry 0.5 s, serial_bridge_node's default): the time from the pty's return to the device's
// next message, median and max.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "bench_util.h"
#include "fleet_mapping/firmware_sim/avr_rig.h"
#include "fleet_mapping/serial_bridge/rosserial_port.h"

namespace fsim = fleet_mapping::firmware_sim;
namespace sb = fleet_mapping::serial_bridge;
using fm_bench::Clock;
using fm_bench::percentile;

namespace {

double msBetween(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

// bootloader_s > 0: the port opens as the device resets; only the first answer is measured.
void benchBaud(const std::string& elf, unsigned baud, double bootloader_s = 0.0) {
  fsim::AvrRigSettings s;
  s.elf = elf;
  s.pty_link = "/tmp/bench_serial_" + std::to_string(::getpid()) + "_" + std::to_string(baud);
  s.bootloader_s = bootloader_s;
  fsim::AvrRig rig(s);
  rig.start();
  if (bootloader_s == 0.0) std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the firmware boots

  std::condition_variable cv;
  Clock::time_point opened, first_reply, negotiated;
  bool got_first = false;
  int pong = -1;
  sb::RosserialHost::Callbacks hc;
  hc.now = [](uint32_t& sec, uint32_t& nsec) { sec = 1, nsec = 0; };
  hc.on_topic = [&](const sb::DeviceTopic&, bool) {  // the device's answer to the topic request
    negotiated = Clock::now();
    if (!got_first) got_first = true, first_reply = negotiated;
  };
  hc.on_message = [&](const sb::DeviceTopic& t, const uint8_t* p, size_t n) {
    if (t.name == "robot/pong" && n == 1) pong = p[0], cv.notify_all();
  };
  sb::RosserialPort::Events ev;
  ev.opened = [&] { opened = Clock::now(); };
  sb::RosserialPort port(s.pty_link, baud, 0.2, hc, ev);
  port.start();
  {
    std::unique_lock<std::mutex> lock(port.mutex());
    cv.wait_for(lock, std::chrono::seconds(5), [&] { return port.host().subscribers().count("robot/ping") && port.host().publishers().size() >= 6; });
  }
  if (bootloader_s > 0.0)
    return (void)std::printf("first_message_ms_%u_with_bootloader: %.2f ms (%.1f s in the bootloader)\n", baud,
                             got_first ? msBetween(opened, first_reply) : -1.0, bootloader_s);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the time reply makes the firmware publish
  std::vector<double> rtt;
  int lost = 0;
  for (int k = 0; k < 300; ++k) {
    const uint8_t v = static_cast<uint8_t>(k);
    std::unique_lock<std::mutex> lock(port.mutex());
    std::string why;
    pong = -1;
    const Clock::time_point t0 = Clock::now();
    if (!port.host().send("robot/ping", &v, 1, why)) return (void)std::printf("# %u baud: ping not sent: %s\n", baud, why.c_str());
    if (cv.wait_for(lock, std::chrono::milliseconds(200), [&] { return pong == v; })) rtt.push_back(fm_bench::msSince(t0));
    else ++lost;
    lock.unlock();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::printf("first_message_ms_%u: %.2f ms\n", baud, got_first ? msBetween(opened, first_reply) : -1.0);
  std::printf("negotiated_ms_%u: %.2f ms\n", baud, msBetween(opened, negotiated));
  std::printf("round_trip_ms_median_%u: %.2f ms\n", baud, percentile(rtt, 0.5));
  std::printf("round_trip_ms_p95_%u: %.2f ms\n", baud, percentile(rtt, 0.95));
  std::printf("round_trip_ms_max_%u: %.2f ms\n", baud, percentile(rtt, 1.0));
  std::printf("round_trip_lost_%u: %d count\n", baud, lost);
  std::printf("wire_floor_ms_%u: %.2f ms\n", baud, 2 * 9 * 10 * 1000.0 / baud);  // two 9-byte frames, 10 bits a byte
}

// 60 s of pings every 100 ms through a host that drops a device after sync_timeout_s without a time request.
void benchSyncRule(const std::string& elf, double sync_timeout_s, const char* tag) {
  fsim::AvrRigSettings s;
  s.elf = elf;
  s.pty_link = "/tmp/bench_serial_" + std::to_string(::getpid()) + "_" + tag;
  fsim::AvrRig rig(s);
  rig.start();
  int pong = -1;
  std::condition_variable cv;
  sb::RosserialHost::Callbacks hc;
  hc.now = [](uint32_t& sec, uint32_t& nsec) { sec = 1, nsec = 0; };
  hc.on_message = [&](const sb::DeviceTopic& t, const uint8_t* p, size_t n) {
    if (t.name == "robot/pong" && n == 1) pong = p[0], cv.notify_all();
  };
  sb::RosserialPort port(s.pty_link, 115200, 0.2, hc, {}, sync_timeout_s);
  port.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));  // negotiated and synced
  int lost = 0;
  const Clock::time_point end = Clock::now() + std::chrono::seconds(60);
  for (int k = 0; Clock::now() < end; ++k) {
    port.tick();
    const uint8_t v = static_cast<uint8_t>(k);
    std::unique_lock<std::mutex> lock(port.mutex());
    std::string why;
    pong = -1;
    if (!port.host().send("robot/ping", &v, 1, why) || !cv.wait_for(lock, std::chrono::milliseconds(100), [&] { return pong == v; })) ++lost;
    lock.unlock();
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  std::lock_guard<std::mutex> lock(port.mutex());
  std::printf("%s_rule_resyncs_60s: %llu count\n", tag, static_cast<unsigned long long>(port.host().counters().renegotiations));
  std::printf("%s_rule_lost_60s: %d count\n", tag, lost);
}

// The pty gone for 1 s, kUnplugs times, while a 100 Hz sender runs: ms from its return to the next data.
void benchUnplug(const std::string& elf) {
  constexpr int kUnplugs = 5;
  fsim::AvrRigSettings s;
  s.elf = elf;
  s.pty_link = "/tmp/bench_serial_" + std::to_string(::getpid()) + "_unplug";
  fsim::AvrRig rig(s);
  rig.start();
  std::atomic<double> last{-1.0};
  sb::RosserialHost::Callbacks hc;
  hc.now = [](uint32_t& sec, uint32_t& nsec) { sec = 1, nsec = 0; };
  hc.on_message = [&](const sb::DeviceTopic& t, const uint8_t*, size_t) {
    if (t.name == "robot/current/left") last = sb::RosserialPort::now();
  };
  sb::RosserialPort port(s.pty_link, 115200, 0.5, hc, {});
  port.start();
  std::atomic<bool> sending{true};
  std::thread sender([&] {
    const uint8_t speed[4] = {0, 0, 0x80, 0x3E};  // 0.25f
    for (std::string why; sending; std::this_thread::sleep_for(std::chrono::milliseconds(10))) {
      std::lock_guard<std::mutex> lock(port.mutex());
      port.host().send("robot/motor/left/speed", speed, 4, why);
    }
  });
  auto waitFor = [&](double after, double seconds) {  // ticking the port at 10 Hz, as the node does
    for (const double end = sb::RosserialPort::now() + seconds; sb::RosserialPort::now() < end && last.load() <= after;)
      port.tick(), std::this_thread::sleep_for(std::chrono::milliseconds(100));
    return last.load() > after;
  };
  std::vector<double> back_ms;
  int never = 0;
  waitFor(0.0, 5.0);
  for (int k = 0; k < kUnplugs; ++k) {
    rig.dropPty();
    std::this_thread::sleep_for(std::chrono::seconds(1));
    rig.restorePty();
    const double back_at = sb::RosserialPort::now();
    if (waitFor(back_at, 5.0)) back_ms.push_back((last.load() - back_at) * 1e3);
    else ++never;
  }
  sending = false;
  sender.join();
  std::printf("unplug_data_back_ms_median: %.0f ms\n", back_ms.empty() ? -1.0 : percentile(back_ms, 0.5));
  std::printf("unplug_data_back_ms_max: %.0f ms\n", back_ms.empty() ? -1.0 : percentile(back_ms, 1.0));
  std::printf("unplug_data_never_back: %d count\n", never);
}

}  // namespace

int main() {
  const std::string dir = FM_FIRMWARE_DIR;
  benchBaud(dir + "/tracked_robot_57600.elf", 57600);
  benchBaud(dir + "/tracked_robot.elf", 115200);
  benchBaud(dir + "/tracked_robot.elf", 115200, 1.5);
  benchSyncRule(dir + "/tracked_robot.elf", 5.0, "server");
  benchSyncRule(dir + "/tracked_robot.elf", 15.0, "python");
  benchUnplug(dir + "/tracked_robot.elf");
  return 0;
}
