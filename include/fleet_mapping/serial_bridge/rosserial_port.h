#pragma once
// A rosserial host on a serial port: the session (RosserialHost) and the port (SerialPortLink) wired together
// under one lock: the port opening starts a negotiation, closing forgets it, bytes and quiet lines go to the
// session, the session's frames go out on the port. One clock (steady, seconds) for both.
#include <functional>
#include <mutex>
#include <string>

#include "fleet_mapping/serial_bridge/rosserial_host.h"
#include "fleet_mapping/serial_bridge/serial_port_link.h"

namespace fleet_mapping {
namespace serial_bridge {

class RosserialPort {
 public:
  struct Events {  // each called on the port's thread with the lock held, after the session saw it
    std::function<void()> opened;
    std::function<void(const std::string& why)> closed;
    std::function<void()> bytes;
  };
  // host.write is set here (to the port); the rest of host is the caller's.
  RosserialPort(const std::string& device, unsigned baud, double retry_s, RosserialHost::Callbacks host, Events events = {},
                double sync_timeout_s = 5.0);
  ~RosserialPort();  // tells the device the host goes away
  void start() { link_.start(); }
  void tick();       // re-asks for topics while none came

  // The session, for callers that hold mutex().
  std::mutex& mutex() { return m_; }
  RosserialHost& host() { return host_; }
  const SerialPortLink& link() const { return link_; }
  static double now();

 private:
  static RosserialHost::Callbacks withWrite(RosserialHost::Callbacks cb, SerialPortLink*& link);
  SerialPortLink::Callbacks linkCallbacks();

  std::mutex m_;
  Events events_;
  SerialPortLink* link_ptr_ = nullptr;  // for host's write, set before any byte can flow
  RosserialHost host_;
  SerialPortLink link_;
};

}  // namespace serial_bridge
}  // namespace fleet_mapping
