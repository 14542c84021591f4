#include "fleet_mapping/serial_bridge/rosserial_host.h"

namespace fleet_mapping {
namespace serial_bridge {

RosserialHost::RosserialHost(Callbacks cb, double sync_timeout_s)
    : cb_(std::move(cb)), rx_(kBufferBytes), tx_(kBufferBytes + RSW_OVERHEAD), sync_timeout_s_(sync_timeout_s) {
  rsw_parser_init(&parser_, rx_.data(), kBufferBytes, &RosserialHost::frameThunk, this);
}

void RosserialHost::frameThunk(void* self, uint16_t topic, const uint8_t* payload, uint16_t len) {
  static_cast<RosserialHost*>(self)->onFrame(topic, payload, len);
}

void RosserialHost::connected(double now_s) {
  connected_ = true;
  rsw_parser_reset(&parser_);
  requestTopics(now_s);
}

void RosserialHost::disconnected() {
  connected_ = false;
  forget();
}

void RosserialHost::forget() {
  publishers_.clear(), subscribers_.clear(), services_.clear(), service_ids_.clear();
}

void RosserialHost::requestTopics(double now_s) {
  sendFrame(RSW_ID_PUBLISHER, nullptr, 0);
  last_request_s_ = now_s;
}

void RosserialHost::tick(double now_s) {
  if (!connected_) return;
  if (negotiated() && now_s - last_sync_s_ > sync_timeout_s_)
    return lose("no time request for " + std::to_string(now_s - last_sync_s_).substr(0, 4) + " s", now_s);
  if (!negotiated() && now_s - last_request_s_ >= 1.0) requestTopics(now_s);
}

void RosserialHost::lose(const std::string& why, double now_s) {
  forget();
  ++count_.renegotiations;
  if (cb_.on_lost) cb_.on_lost(why);
  requestTopics(now_s);
}

void RosserialHost::feed(const uint8_t* data, size_t n, double now_s) {
  now_s_ = now_s;
  for (size_t i = 0; i < n; ++i) rsw_feed(&parser_, data[i]);
}

void RosserialHost::quiet() { rsw_parser_flush(&parser_); }

void RosserialHost::sendFrame(uint16_t topic, const uint8_t* payload, size_t n) {
  const uint16_t size = rsw_encode(tx_.data(), static_cast<uint16_t>(tx_.size()), topic, payload, static_cast<uint16_t>(n));
  if (size && cb_.write) cb_.write(tx_.data(), size);
}

void RosserialHost::onTopicInfo(const uint8_t* payload, uint16_t len, bool device_publishes) {
  rsw_reader r = rsw_reader_on(payload, len);
  char name[256], type[256], md5[64];
  DeviceTopic t;
  t.id = rsw_get_u16(&r);
  rsw_get_string(&r, name, sizeof name), rsw_get_string(&r, type, sizeof type), rsw_get_string(&r, md5, sizeof md5);
  t.buffer_size = rsw_get_i32(&r);
  if (!r.ok) return;  // older clients leave buffer_size out; we need it to refuse oversize messages
  t.name = name, t.type = type, t.md5 = md5;
  if (!negotiated()) last_sync_s_ = now_s_;  // a new session: its time requests are due from now
  if (device_publishes) publishers_[t.id] = t;
  else subscribers_[t.name] = t;
  if (cb_.on_topic) cb_.on_topic(t, device_publishes);
}

void RosserialHost::onServiceInfo(uint16_t kind, const uint8_t* payload, uint16_t len) {
  rsw_reader r = rsw_reader_on(payload, len);
  char name[256], type[256], md5[64];
  const uint16_t id = rsw_get_u16(&r);
  rsw_get_string(&r, name, sizeof name), rsw_get_string(&r, type, sizeof type), rsw_get_string(&r, md5, sizeof md5);
  const int32_t buffer = rsw_get_i32(&r);
  if (!r.ok || id == 0) return;
  if (!negotiated()) last_sync_s_ = now_s_;
  DeviceService& s = services_[name];
  const bool was_complete = s.complete();
  s.name = name, s.type = type;
  s.device_serves = kind < RSW_ID_SERVICE_CLIENT;
  const bool device_publishes = (kind - RSW_ID_SERVICE_SERVER) % 2 == 0;  // 2 and 4: its publisher half
  const bool carries_requests = device_publishes != s.device_serves;      // 3 (it takes requests) and 4 (it sends them)
  (carries_requests ? s.request_md5 : s.response_md5) = md5;
  if (device_publishes) s.from_device = id, service_ids_[id] = s.name;
  else s.to_device = id, s.to_device_buffer = buffer;
  if (s.complete() && !was_complete && cb_.on_service) cb_.on_service(s);
}

bool RosserialHost::onServiceFrame(uint16_t topic, const uint8_t* payload, uint16_t len) {
  const auto id = service_ids_.find(topic);
  if (id == service_ids_.end()) return false;
  const DeviceService& s = services_.at(id->second);
  ++count_.messages_in;
  if (s.complete() && cb_.on_service_message) cb_.on_service_message(s, payload, len);
  return true;
}

void RosserialHost::onParamRequest(const uint8_t* payload, uint16_t len) {
  rsw_reader r = rsw_reader_on(payload, len);
  char name[256];
  rsw_get_string(&r, name, sizeof name);
  if (!r.ok) return;
  std::vector<int32_t> ints;
  std::vector<float> floats;
  if (cb_.param) cb_.param(name, ints, floats);
  std::vector<uint8_t> out(12 + 4 * (ints.size() + floats.size()));
  rsw_writer w = rsw_writer_on(out.data(), static_cast<uint16_t>(out.size()));
  rsw_put_param_reply(&w, ints.data(), static_cast<uint16_t>(ints.size()), floats.data(), static_cast<uint16_t>(floats.size()));
  ++count_.param_requests;
  if (w.ok) sendFrame(RSW_ID_PARAMETER_REQUEST, out.data(), w.len);
}

void RosserialHost::onFrame(uint16_t topic, const uint8_t* payload, uint16_t len) {
  last_frame_s_ = now_s_;
  if (topic == RSW_ID_PUBLISHER || topic == RSW_ID_SUBSCRIBER) return onTopicInfo(payload, len, topic == RSW_ID_PUBLISHER);
  if (topic >= RSW_ID_SERVICE_SERVER && topic < RSW_ID_PARAMETER_REQUEST) return onServiceInfo(topic, payload, len);
  if (topic == RSW_ID_TIME) {
    last_sync_s_ = now_s_;
    uint8_t out[8];
    rsw_writer w = rsw_writer_on(out, sizeof out);
    uint32_t sec = 0, nsec = 0;
    if (cb_.now) cb_.now(sec, nsec);
    rsw_put_time(&w, sec, nsec);
    ++count_.time_requests;
    return sendFrame(RSW_ID_TIME, out, w.len);
  }
  if (topic == RSW_ID_PARAMETER_REQUEST) return onParamRequest(payload, len);
  if (topic == RSW_ID_LOG) {
    rsw_reader r = rsw_reader_on(payload, len);
    char text[256];
    const uint8_t level = rsw_get_u8(&r);
    rsw_get_string(&r, text, sizeof text);
    if (r.ok && cb_.on_log) cb_.on_log(level, text);
    return;
  }
  const auto it = publishers_.find(topic);
  if (it == publishers_.end() && onServiceFrame(topic, payload, len)) return;
  if (it == publishers_.end()) {  // a device that reset publishes before it is asked: ask (once a second)
    ++count_.unknown_topic;
    if (now_s_ - last_request_s_ >= 1.0) negotiated() ? lose("a message on unknown topic id " + std::to_string(topic), now_s_) : requestTopics(now_s_);
    return;
  }
  ++count_.messages_in;
  if (cb_.on_message) cb_.on_message(it->second, payload, len);
}

bool RosserialHost::send(const std::string& topic, const uint8_t* payload, size_t n, std::string& why) {
  const auto it = subscribers_.find(topic);
  if (it == subscribers_.end()) return ++count_.refused_out, why = "the device does not subscribe to " + topic, false;
  return sendFitting(it->second.id, it->second.buffer_size, topic, payload, n, why);
}

bool RosserialHost::sendService(const std::string& name, const uint8_t* payload, size_t n, std::string& why) {
  const auto it = services_.find(name);
  if (it == services_.end() || !it->second.complete())
    return ++count_.refused_out, why = "the device has no service " + name, false;
  return sendFitting(it->second.to_device, it->second.to_device_buffer, name, payload, n, why);
}

bool RosserialHost::sendFitting(uint16_t id, int32_t buffer, const std::string& name, const uint8_t* payload, size_t n,
                                std::string& why) {
  if (n > static_cast<size_t>(buffer) || n + RSW_OVERHEAD > tx_.size())
    return ++count_.refused_out,
           why = name + ": " + std::to_string(n) + " bytes do not fit the device's " + std::to_string(buffer) + "-byte buffer", false;
  sendFrame(id, payload, n);
  ++count_.messages_out;
  return true;
}

void RosserialHost::stop() { sendFrame(RSW_ID_TX_STOP, nullptr, 0); }

const HostCounters& RosserialHost::counters() {
  count_.line = parser_.count;
  return count_;
}

}  // namespace serial_bridge
}  // namespace fleet_mapping
