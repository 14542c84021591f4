#include "fleet_mapping/ros/device_services.h"

#include <ros/ros.h>
#include <ros/service_callback_helper.h>
#include <std_srvs/Empty.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>

#include <chrono>
#include <cstring>
#include <optional>

namespace fleet_mapping {
namespace ros_conv {

namespace sb = serial_bridge;

namespace {

constexpr size_t kMaxQueuedCalls = 8;

std::string serviceMd5(const std::string& type) {
  static const std::map<std::string, std::string> known = {
      {"std_srvs/Empty", ros::service_traits::md5sum<std_srvs::Empty>()},
      {"std_srvs/Trigger", ros::service_traits::md5sum<std_srvs::Trigger>()},
      {"std_srvs/SetBool", ros::service_traits::md5sum<std_srvs::SetBool>()}};
  const auto it = known.find(type);
  return it == known.end() ? "*" : it->second;
}

// roscpp's service reply on the wire: ok byte, uint32 length, then the response (ok) or the error text.
ros::SerializedMessage serviceReply(bool ok, const uint8_t* body, size_t n) {
  ros::SerializedMessage m;
  m.num_bytes = n + 5;
  m.buf.reset(new uint8_t[m.num_bytes]);
  m.buf[0] = ok ? 1 : 0;
  const uint32_t len = static_cast<uint32_t>(n);
  std::memcpy(m.buf.get() + 1, &len, 4);  // little-endian, as ROS serialises (x86, ARM)
  if (n) std::memcpy(m.buf.get() + 5, body, n);
  m.message_start = m.buf.get();
  return m;
}

// A request as roscpp sends it: uint32 length, then the message.
ros::SerializedMessage lengthPrefixed(const std::vector<uint8_t>& body) {
  ros::SerializedMessage m;
  m.num_bytes = body.size() + 4;
  m.buf.reset(new uint8_t[m.num_bytes]);
  const uint32_t len = static_cast<uint32_t>(body.size());
  std::memcpy(m.buf.get(), &len, 4);
  if (!body.empty()) std::memcpy(m.buf.get() + 4, body.data(), body.size());
  m.message_start = m.buf.get() + 4;
  return m;
}

}  // namespace

struct DeviceServices::Served {
  std::string name;
  std::mutex call_mutex;  // one call at a time
  std::mutex m;
  std::condition_variable cv;
  bool waiting = false, dead = false;
  std::optional<std::vector<uint8_t>> response;
  ros::ServiceServer server;
};

// Calls on a served service: the request to the device, its response back (or an error after the timeout).
class RawServiceHelper : public ros::ServiceCallbackHelper {
 public:
  RawServiceHelper(std::shared_ptr<DeviceServices::Served> s, DeviceServices::Send send, double timeout_s)
      : s_(std::move(s)), send_(std::move(send)), timeout_s_(timeout_s) {}
  bool call(ros::ServiceCallbackHelperCallParams& params) override {
    const uint8_t* start = params.request.message_start;
    const size_t n = params.request.num_bytes - static_cast<size_t>(start - params.request.buf.get());
    std::string error;
    const std::optional<std::vector<uint8_t>> res = ask(std::vector<uint8_t>(start, start + n), error);
    params.response = res ? serviceReply(true, res->data(), res->size())
                          : serviceReply(false, reinterpret_cast<const uint8_t*>(error.data()), error.size());
    if (!res) ROS_ERROR("serial_bridge: service %s: %s", s_->name.c_str(), error.c_str());
    return res.has_value();
  }

 private:
  std::optional<std::vector<uint8_t>> ask(const std::vector<uint8_t>& request, std::string& error) {
    std::lock_guard<std::mutex> one(s_->call_mutex);
    {
      std::lock_guard<std::mutex> l(s_->m);
      if (s_->dead) return error = "the device's session is gone", std::nullopt;
      s_->waiting = true, s_->response.reset();
    }
    if (!send_(s_->name, request, error)) return std::nullopt;
    std::unique_lock<std::mutex> l(s_->m);
    const bool answered = s_->cv.wait_for(l, std::chrono::duration<double>(timeout_s_), [&] { return s_->response || s_->dead; });
    s_->waiting = false;
    if (s_->response) return std::move(s_->response);
    return error = answered ? "the device's session ended before it answered" : "no response from the device in " +
                                                                                     std::to_string(timeout_s_).substr(0, 4) + " s",
           std::nullopt;
  }
  std::shared_ptr<DeviceServices::Served> s_;
  DeviceServices::Send send_;
  double timeout_s_;
};

DeviceServices::DeviceServices(ros::NodeHandle nh, Send send, double timeout_s)
    : nh_(nh), send_(std::move(send)), timeout_s_(timeout_s), worker_([this] { work(); }) {}

DeviceServices::~DeviceServices() {
  {
    std::lock_guard<std::mutex> l(queue_mutex_);
    stopping_ = true;
  }
  queue_cv_.notify_all();
  worker_.join();
}

void DeviceServices::add(const sb::DeviceService& s) {
  if (s.device_serves) return to_advertise_.push_back(s);
  ROS_INFO("serial_bridge: the device calls service %s [%s]", s.name.c_str(), s.type.c_str());
}

std::shared_ptr<DeviceServices::Served> DeviceServices::advertise(const sb::DeviceService& s) {
  auto served = std::make_shared<Served>();
  served->name = s.name;
  ros::AdvertiseServiceOptions o;
  o.service = s.name, o.md5sum = serviceMd5(s.type), o.datatype = s.type;
  o.req_datatype = s.type + "Request", o.res_datatype = s.type + "Response";
  o.helper = boost::make_shared<RawServiceHelper>(served, send_, timeout_s_);
  served->server = nh_.advertiseService(o);
  if (served->server) ROS_INFO("serial_bridge: serving %s [%s] for the device", s.name.c_str(), s.type.c_str());
  return served;
}

void DeviceServices::onMessage(const sb::DeviceService& s, const uint8_t* p, size_t n) {
  if (s.device_serves) {
    const auto it = served_.find(s.name);
    if (it == served_.end()) return;
    std::lock_guard<std::mutex> l(it->second->m);
    if (!it->second->waiting) {
      ROS_WARN("serial_bridge: %s: a response nobody asked for, dropped", s.name.c_str());
      return;
    }
    it->second->response.emplace(p, p + n);
    it->second->cv.notify_all();
    return;
  }
  std::lock_guard<std::mutex> l(queue_mutex_);
  if (queue_.size() >= kMaxQueuedCalls) {
    ROS_ERROR("serial_bridge: the device calls %s faster than it is answered: call dropped", s.name.c_str());
    return;
  }
  queue_.push_back({s, std::vector<uint8_t>(p, p + n)});
  queue_cv_.notify_one();
}


void DeviceServices::retire() {
  for (auto& kv : served_) {
    std::lock_guard<std::mutex> l(kv.second->m);
    kv.second->dead = true;
    kv.second->cv.notify_all();
    retired_.push_back(kv.second);
  }
  served_.clear(), to_advertise_.clear();
  ++session_;
}

void DeviceServices::maintain(std::mutex& port_mutex) {
  std::vector<std::shared_ptr<Served>> dead;
  std::vector<sb::DeviceService> fresh;
  uint64_t session = 0;
  {
    std::lock_guard<std::mutex> lock(port_mutex);
    dead.swap(retired_), fresh.swap(to_advertise_);
    session = session_;
  }
  for (auto& d : dead) d->server.shutdown();  // here, before their names are advertised again
  for (const sb::DeviceService& s : fresh) {
    std::shared_ptr<Served> served = advertise(s);
    std::lock_guard<std::mutex> lock(port_mutex);
    if (session == session_) served_[s.name] = served;
    else retired_.push_back(served);  // that session ended meanwhile
  }
}

void DeviceServices::work() {
  for (;;) {
    Call c;
    {
      std::unique_lock<std::mutex> l(queue_mutex_);
      queue_cv_.wait(l, [&] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      c = std::move(queue_.front());
      queue_.pop_front();
    }
    const std::string md5 = serviceMd5(c.service.type);
    ros::ServiceClientOptions options(c.service.name, md5, false, ros::M_string());
    ros::ServiceClient client = nh_.serviceClient(options);
    ros::SerializedMessage res;
    if (!client.call(lengthPrefixed(c.request), res, md5)) {
      ROS_ERROR("serial_bridge: the device called %s [%s]: the call failed (not answered)", c.service.name.c_str(), c.service.type.c_str());
      continue;
    }
    const size_t n = res.num_bytes - static_cast<size_t>(res.message_start - res.buf.get());
    std::string why;
    if (!send_(c.service.name, std::vector<uint8_t>(res.message_start, res.message_start + n), why))
      ROS_ERROR("serial_bridge: the response to the device's call of %s not sent: %s", c.service.name.c_str(), why.c_str());
  }
}

}  // namespace ros_conv
}  // namespace fleet_mapping
