#pragma once
// A serial device kept open (boost::asio): raw 8N1 at the given baud, read in a thread of its own, bytes
// handed on as they come (no per-frame timeout), a "quiet" call once the line has been silent for 2 ms, and,
// when the device fails or vanishes, closed and opened again every retry seconds until it is back.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace fleet_mapping {
namespace serial_bridge {

class SerialPortLink {
 public:
  struct Callbacks {
    std::function<void()> opened;
    std::function<void(const std::string& why)> closed;
    std::function<void(const uint8_t*, size_t)> bytes;
    std::function<void()> quiet;
  };
  SerialPortLink(std::string device, unsigned baud, double retry_s, Callbacks cb);
  ~SerialPortLink();
  void start();
  bool write(const uint8_t* data, size_t n);  // queued on the port's thread; false when it is not open
  bool isOpen() const { return open_.load(); }
  uint64_t reconnects() const { return reconnects_.load(); }
  uint64_t openFailures() const { return open_failures_.load(); }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::atomic<bool> open_{false};
  std::atomic<uint64_t> reconnects_{0}, open_failures_{0};
};

}  // namespace serial_bridge
}  // namespace fleet_mapping
