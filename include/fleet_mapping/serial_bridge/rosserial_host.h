#pragma once
// The host's end of a rosserial session, without ROS or a port: asks the device for its topics (at once on
// connect, again every second until they come), answers its time requests, hands its messages on, and
// checks what goes to it against the buffer it declared (a payload larger than the buffer_size of the topic's
// TopicInfo is refused, as rosserial_python does; the frame's 8 bytes do not count). A device that stops asking
// for the time for sync_timeout (rosserial_server's 5 s; stock clients ask every 2.5 s), or sends on a topic id
// it never announced (it reset), is negotiated again: its topics are forgotten (on_lost) and asked for anew.
// Services both ways: a device's service server (its request subscriber and response publisher, TopicInfo ids
// 3 and 2) and service client (request publisher and response subscriber, ids 4 and 5) become one
// DeviceService each once both halves are announced; requests and responses pass as raw payloads.
// Bytes in by feed(), bytes out through the write callback. Any rosserial device, ours or stock.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "rosserial_wire.h"

namespace fleet_mapping {
namespace serial_bridge {

struct DeviceTopic {
  uint16_t id = 0;
  std::string name, type, md5;
  int32_t buffer_size = 0;  // the device's buffer for this topic's messages
};

// A service the device serves (device_serves: requests go to it, responses come back) or calls (requests come
// from it, responses go to it). Ids are the device's topic ids of the two halves; 0 while a half is unknown.
struct DeviceService {
  std::string name, type, request_md5, response_md5;
  bool device_serves = true;
  uint16_t to_device = 0, from_device = 0;
  int32_t to_device_buffer = 0;  // the device's buffer for what goes to it
  bool complete() const { return to_device != 0 && from_device != 0; }
};

struct HostCounters {
  rsw_counters line{};          // frames, checksum errors, resyncs, oversize, ...
  uint64_t time_requests = 0, param_requests = 0, messages_in = 0, messages_out = 0, refused_out = 0, unknown_topic = 0;
  uint64_t renegotiations = 0;  // sessions lost (silence, an unknown topic id) and asked for topics again
};

class RosserialHost {
 public:
  struct Callbacks {
    std::function<void(const uint8_t*, size_t)> write;                          // to the port
    std::function<void(uint32_t& sec, uint32_t& nsec)> now;                      // the host clock
    std::function<void(const DeviceTopic&, bool device_publishes)> on_topic;    // negotiated
    std::function<void(const DeviceTopic&, const uint8_t*, size_t)> on_message; // from a device publisher
    std::function<void(uint8_t level, const std::string&)> on_log;
    std::function<void(const DeviceService&)> on_service;                        // both halves announced
    // from the device: a response (device_serves) or a request (it calls)
    std::function<void(const DeviceService&, const uint8_t*, size_t)> on_service_message;
    std::function<void(const std::string& why)> on_lost;  // the topics are forgotten; a new negotiation follows
    // A parameter the device asks for (rosserial_msgs/RequestParam): fill ints/floats; nothing when unknown.
    std::function<void(const std::string& name, std::vector<int32_t>& ints, std::vector<float>& floats)> param;
  };

  explicit RosserialHost(Callbacks cb, double sync_timeout_s = 5.0);
  void connected(double now_s);     // the port opened: ask for topics
  void disconnected();              // the port is gone: forget the topics
  void feed(const uint8_t* data, size_t n, double now_s);
  void quiet();                     // no bytes for a while: a held frame is delivered
  void tick(double now_s);          // re-asks for topics while none came; a silent device is negotiated again
  // A message for a device subscriber; false with why when there is none of that name or it does not fit.
  bool send(const std::string& topic, const uint8_t* payload, size_t n, std::string& why);
  // A request for a service the device serves, or a response to one it called; false with why as send().
  bool sendService(const std::string& name, const uint8_t* payload, size_t n, std::string& why);
  void stop();                      // tells the device the host goes away (TX stop)

  bool negotiated() const { return !publishers_.empty() || !subscribers_.empty() || !services_.empty(); }
  bool synced(double now_s) const { return negotiated() && now_s - last_sync_s_ <= sync_timeout_s_; }
  double lastFrameTime() const { return last_frame_s_; }
  const HostCounters& counters();
  const std::map<uint16_t, DeviceTopic>& publishers() const { return publishers_; }
  const std::map<std::string, DeviceTopic>& subscribers() const { return subscribers_; }
  const std::map<std::string, DeviceService>& services() const { return services_; }

  static constexpr uint16_t kBufferBytes = 4096;  // the largest frame taken from a device

 private:
  static void frameThunk(void* self, uint16_t topic, const uint8_t* payload, uint16_t len);
  void onFrame(uint16_t topic, const uint8_t* payload, uint16_t len);
  void onTopicInfo(const uint8_t* payload, uint16_t len, bool device_publishes);
  void onServiceInfo(uint16_t kind, const uint8_t* payload, uint16_t len);
  bool onServiceFrame(uint16_t topic, const uint8_t* payload, uint16_t len);
  void onParamRequest(const uint8_t* payload, uint16_t len);
  void forget();
  void sendFrame(uint16_t topic, const uint8_t* payload, size_t n);
  bool sendFitting(uint16_t id, int32_t buffer, const std::string& name, const uint8_t* payload, size_t n, std::string& why);
  void requestTopics(double now_s);
  void lose(const std::string& why, double now_s);

  Callbacks cb_;
  std::vector<uint8_t> rx_, tx_;
  rsw_parser parser_;
  HostCounters count_;
  std::map<uint16_t, DeviceTopic> publishers_;
  std::map<std::string, DeviceTopic> subscribers_;
  std::map<std::string, DeviceService> services_;
  std::map<uint16_t, std::string> service_ids_;  // from_device id -> service name
  double sync_timeout_s_;
  double now_s_ = 0.0, last_request_s_ = -1e9, last_frame_s_ = -1e9, last_sync_s_ = -1e9;
  bool connected_ = false;
};

}  // namespace serial_bridge
}  // namespace fleet_mapping
