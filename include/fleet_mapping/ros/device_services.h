#pragma once
// The serial bridge's rosserial services on the ROS side, raw payloads both ways (no types compiled in):
// - a service the device serves is advertised on ROS; a call sends the request to the device and waits up to
//   the timeout for its response (one call at a time per service: rosserial's replies carry no call id);
// - a service the device calls is called on ROS from a worker thread, the response sent back to the device
//   (a failed call is logged and not answered, as rosserial_python does).
// The service md5 is the real one for std_srvs' types and "*" (any) otherwise: roscpp accepts "*" both as
// client and server (stock_client.test passed with the table off).
#include <ros/node_handle.h>
#include <ros/service_server.h>

#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "fleet_mapping/serial_bridge/rosserial_host.h"

namespace fleet_mapping {
namespace ros_conv {

class DeviceServices {
 public:
  // To the device; takes the port's lock itself. False with why when it was not sent.
  using Send = std::function<bool(const std::string& name, const std::vector<uint8_t>& payload, std::string& why)>;
  DeviceServices(ros::NodeHandle nh, Send send, double timeout_s);
  ~DeviceServices();
  void add(const serial_bridge::DeviceService& s);                                   // port lock held
  void onMessage(const serial_bridge::DeviceService& s, const uint8_t* p, size_t n);  // port lock held
  void retire();  // the session is gone (port lock held): waiting calls fail, servers shut down in maintain()
  // On a timer, without the port lock (a server's shutdown waits for its running call, which may want the
  // lock): retired servers shut down, then the new session's advertised.
  void maintain(std::mutex& port_mutex);

  struct Served;  // a device's service advertised on ROS

 private:
  struct Call {
    serial_bridge::DeviceService service;
    std::vector<uint8_t> request;
  };
  std::shared_ptr<Served> advertise(const serial_bridge::DeviceService& s);
  void work();  // the worker: the device's calls, one after another

  ros::NodeHandle nh_;
  Send send_;
  double timeout_s_;
  std::map<std::string, std::shared_ptr<Served>> served_;
  std::vector<std::shared_ptr<Served>> retired_;
  std::vector<serial_bridge::DeviceService> to_advertise_;  // this session's, for maintain()
  uint64_t session_ = 0;                                      // counts retire()s
  std::mutex queue_mutex_;
  std::condition_variable queue_cv_;
  std::deque<Call> queue_;
  bool stopping_ = false;
  std::thread worker_;
};

}  // namespace ros_conv
}  // namespace fleet_mapping
