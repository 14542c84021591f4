#include "fleet_mapping/serial_bridge/rosserial_port.h"

#include <chrono>

namespace fleet_mapping {
namespace serial_bridge {

double RosserialPort::now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

RosserialHost::Callbacks RosserialPort::withWrite(RosserialHost::Callbacks cb, SerialPortLink*& link) {
  cb.write = [&link](const uint8_t* d, size_t n) { link->write(d, n); };
  return cb;
}

RosserialPort::RosserialPort(const std::string& device, unsigned baud, double retry_s, RosserialHost::Callbacks host, Events events,
                             double sync_timeout_s)
    : events_(std::move(events)), host_(withWrite(std::move(host), link_ptr_), sync_timeout_s),
      link_(device, baud, retry_s, linkCallbacks()) {
  link_ptr_ = &link_;
}

RosserialPort::~RosserialPort() {
  std::lock_guard<std::mutex> lock(m_);
  host_.stop();
}

void RosserialPort::tick() {
  std::lock_guard<std::mutex> lock(m_);
  host_.tick(now());
}

SerialPortLink::Callbacks RosserialPort::linkCallbacks() {
  SerialPortLink::Callbacks cb;
  cb.opened = [this] {
    std::lock_guard<std::mutex> lock(m_);
    host_.connected(now());
    if (events_.opened) events_.opened();
  };
  cb.closed = [this](const std::string& why) {
    std::lock_guard<std::mutex> lock(m_);
    host_.disconnected();
    if (events_.closed) events_.closed(why);
  };
  cb.bytes = [this](const uint8_t* d, size_t n) {
    std::lock_guard<std::mutex> lock(m_);
    host_.feed(d, n, now());
    if (events_.bytes) events_.bytes();
  };
  cb.quiet = [this] {
    std::lock_guard<std::mutex> lock(m_);
    host_.quiet();
  };
  return cb;
}

}  // namespace serial_bridge
}  // namespace fleet_mapping
