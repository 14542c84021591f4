// The laptop's end of the serial link to the robot's microcontroller: a rosserial host (protocol rev 2) for
// this firmware or any stock rosserial client. Opens ~port at ~baud, asks for the device's topics, publishes
// and subscribes them (any message type, as topic_tools::ShapeShifter), and keeps going through corrupt bytes,
// oversize messages and the device vanishing (it reopens the port every ~retry s) or resetting (a device that
// stops asking for the time for ~sync_timeout s is negotiated again). The device's rosserial services go both
// ways (a device's service server is advertised on ROS, its calls are made on ROS; ~service_timeout s for its
// answers). Link state and counters go to /diagnostics.
#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Float32.h>
#include <std_msgs/Float32MultiArray.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Int16.h>
#include <std_msgs/String.h>
#include <std_msgs/UInt16MultiArray.h>
#include <std_msgs/UInt8.h>
#include <topic_tools/shape_shifter.h>

#include <map>
#include <mutex>

#include "fleet_mapping/ros/device_services.h"
#include "fleet_mapping/serial_bridge/rosserial_port.h"

namespace sb = fleet_mapping::serial_bridge;

namespace {

// Full definitions of the common std_msgs types, for tools (rosbag) that want them; others go without.
std::string definitionOf(const std::string& type) {
  static const std::map<std::string, std::string> known = {
      {"std_msgs/Float32", ros::message_traits::definition<std_msgs::Float32>()},
      {"std_msgs/Float64", ros::message_traits::definition<std_msgs::Float64>()},
      {"std_msgs/UInt8", ros::message_traits::definition<std_msgs::UInt8>()},
      {"std_msgs/Int16", ros::message_traits::definition<std_msgs::Int16>()},
      {"std_msgs/Bool", ros::message_traits::definition<std_msgs::Bool>()},
      {"std_msgs/String", ros::message_traits::definition<std_msgs::String>()},
      {"std_msgs/UInt16MultiArray", ros::message_traits::definition<std_msgs::UInt16MultiArray>()},
      {"std_msgs/Float32MultiArray", ros::message_traits::definition<std_msgs::Float32MultiArray>()}};
  const auto it = known.find(type);
  return it == known.end() ? std::string() : it->second;
}

class SerialBridge {
 public:
  explicit SerialBridge(ros::NodeHandle nh, ros::NodeHandle pnh)
      : nh_(nh), pnh_(pnh), port_name_(pnh.param<std::string>("port", "/dev/ttyACM0")),
        services_(nh, [this](const std::string& name, const std::vector<uint8_t>& payload, std::string& why) {
          std::lock_guard<std::mutex> lock(port_.mutex());
          return port_.host().sendService(name, payload.data(), payload.size(), why);
        }, pnh.param("service_timeout", 2.0)),
        port_(port_name_, static_cast<unsigned>(pnh.param("baud", 115200)), pnh.param("retry", 0.5), hostCallbacks(),
              portEvents(), pnh.param("sync_timeout", 5.0)) {
    updater_.setHardwareID(port_name_);
    updater_.add("serial link", this, &SerialBridge::diagnose);
    timer_ = nh_.createWallTimer(ros::WallDuration(0.1), [this](const ros::WallTimerEvent&) {
      port_.tick();
      buryRetired();
      updater_.update();
    });
    port_.start();
    ROS_INFO("serial_bridge: %s at %d baud", port_name_.c_str(), pnh.param("baud", 115200));
  }

 private:
  sb::RosserialHost::Callbacks hostCallbacks() {
    sb::RosserialHost::Callbacks cb;
    cb.now = [](uint32_t& sec, uint32_t& nsec) {
      const ros::Time t = ros::Time::now();
      sec = t.sec, nsec = t.nsec;
    };
    cb.on_topic = [this](const sb::DeviceTopic& t, bool publishes) { publishes ? advertise(t) : subscribe(t); };
    cb.on_message = [this](const sb::DeviceTopic& t, const uint8_t* p, size_t n) { republish(t, p, n); };
    cb.on_service = [this](const sb::DeviceService& s) { services_.add(s); };
    cb.on_service_message = [this](const sb::DeviceService& s, const uint8_t* p, size_t n) { services_.onMessage(s, p, n); };
    cb.param = [this](const std::string& name, std::vector<int32_t>& ints, std::vector<float>& floats) {
      XmlRpc::XmlRpcValue v;
      if (!lookUp(name, v)) return;
      auto add = [&](XmlRpc::XmlRpcValue& x) {
        if (x.getType() == XmlRpc::XmlRpcValue::TypeInt) ints.push_back(static_cast<int>(x));
        else if (x.getType() == XmlRpc::XmlRpcValue::TypeBoolean) ints.push_back(static_cast<bool>(x) ? 1 : 0);
        else if (x.getType() == XmlRpc::XmlRpcValue::TypeDouble) floats.push_back(static_cast<float>(static_cast<double>(x)));
      };
      if (v.getType() == XmlRpc::XmlRpcValue::TypeArray)
        for (int i = 0; i < v.size(); ++i) add(v[i]);
      else
        add(v);
      ROS_INFO("serial_bridge: the device asked for %s (%zu ints, %zu floats)", name.c_str(), ints.size(), floats.size());
    };
    cb.on_lost = [this](const std::string& why) {
      ROS_WARN("serial_bridge: lost the device's session (%s); asking for its topics again", why.c_str());
      retire();
    };
    cb.on_log = [](uint8_t level, const std::string& text) {
      if (level >= 3) ROS_ERROR("device: %s", text.c_str());
      else if (level == 2) ROS_WARN("device: %s", text.c_str());
      else ROS_INFO("device: %s", text.c_str());
    };
    return cb;
  }

  sb::RosserialPort::Events portEvents() {
    sb::RosserialPort::Events ev;
    ev.opened = [this] {
      opened_at_ = ros::WallTime::now(), first_frame_logged_ = false;
      ROS_INFO("serial_bridge: %s open, asking for topics", port_name_.c_str());
    };
    ev.closed = [this](const std::string& why) {
      retire();
      ROS_WARN("serial_bridge: %s closed (%s); retrying", port_name_.c_str(), why.c_str());
    };
    ev.bytes = [this] {
      if (first_frame_logged_ || port_.host().counters().line.frames == 0) return;
      first_frame_logged_ = true;
      ROS_INFO("serial_bridge: first frame %.1f ms after opening", (ros::WallTime::now() - opened_at_).toSec() * 1e3);
    };
    return ev;
  }

  // A parameter the device asks for: "~name" is the bridge's private one (as rosserial_python resolves it), else
  // the bridge's private one of that name, else the namespace's. A name ROS refuses is answered with nothing.
  bool lookUp(const std::string& name, XmlRpc::XmlRpcValue& v) {
    try {
      if (!name.empty() && name[0] == '~') return pnh_.getParam(name.substr(1), v);
      return pnh_.getParam(name, v) || nh_.getParam(name, v);
    } catch (const ros::InvalidNameException& e) {
      ROS_ERROR("serial_bridge: the device asked for parameter '%s': %s", name.c_str(), e.what());
      return false;
    }
  }

  // The topics are gone (lock held): their publishers go now, their subscriptions on the timer, outside the lock
  // (a subscription's destructor waits for its running callbacks, which wait for the lock).
  void retire() {
    for (auto& s : subs_) retired_.push_back(std::move(s.second));
    subs_.clear(), pubs_.clear();
    services_.retire();
  }

  void buryRetired() {
    std::vector<ros::Subscriber> dead;
    {
      std::lock_guard<std::mutex> lock(port_.mutex());
      dead.swap(retired_);
    }
    dead.clear();
    services_.maintain(port_.mutex());
  }

  // Every refusal counted; logged at once, then at most every 5 s per topic with how many since.
  void refused(const std::string& topic, const std::string& why) {
    Refusals& r = refusals_[topic];
    ++r.since;
    const ros::WallTime now = ros::WallTime::now();
    if (r.since > 1 && (now - r.logged).toSec() < 5.0) return;
    ROS_ERROR("serial_bridge: not sent: %s (%llu refused on this topic since the last report)", why.c_str(),
              static_cast<unsigned long long>(r.since));
    r.since = 0, r.logged = now;
  }

  // A device publisher: a ROS publisher of its type (called with the port's lock held).
  void advertise(const sb::DeviceTopic& t) {
    topic_tools::ShapeShifter shape;
    shape.morph(t.md5, t.type, definitionOf(t.type), "false");
    pubs_[t.id] = shape.advertise(nh_, t.name, 10);
    ROS_INFO("serial_bridge: publishing %s [%s]", t.name.c_str(), t.type.c_str());
  }

  void republish(const sb::DeviceTopic& t, const uint8_t* payload, size_t n) {
    const auto it = pubs_.find(t.id);
    if (it == pubs_.end()) return;
    boost::shared_ptr<topic_tools::ShapeShifter> msg(new topic_tools::ShapeShifter);
    msg->morph(t.md5, t.type, definitionOf(t.type), "false");
    std::vector<uint8_t> copy(payload, payload + n);
    ros::serialization::IStream in(copy.data(), static_cast<uint32_t>(copy.size()));
    msg->read(in);
    it->second.publish(msg);
  }

  // A device subscriber: a ROS subscription of any type, checked against the device's md5 (lock held).
  void subscribe(const sb::DeviceTopic& t) {
    const std::string name = t.name, md5 = t.md5;
    subs_[name] = nh_.subscribe<topic_tools::ShapeShifter>(name, 10, [this, name, md5](const topic_tools::ShapeShifter::ConstPtr& m) {
      if (md5 != "*" && m->getMD5Sum() != md5) {
        ROS_WARN_THROTTLE(5.0, "serial_bridge: %s carries %s, the device expects md5 %s: dropped", name.c_str(),
                          m->getDataType().c_str(), md5.c_str());
        return;
      }
      std::vector<uint8_t> bytes(m->size());
      ros::serialization::OStream out(bytes.data(), static_cast<uint32_t>(bytes.size()));
      m->write(out);
      std::string why;
      std::lock_guard<std::mutex> lock(port_.mutex());
      if (!port_.host().send(name, bytes.data(), bytes.size(), why)) refused(name, why);
    });
    ROS_INFO("serial_bridge: subscribing %s [%s]", t.name.c_str(), t.type.c_str());
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& s) {
    std::lock_guard<std::mutex> lock(port_.mutex());
    const sb::HostCounters& c = port_.host().counters();
    if (!port_.link().isOpen()) s.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "port closed, retrying");
    else if (!port_.host().negotiated()) s.summary(diagnostic_msgs::DiagnosticStatus::WARN, "open, no topics from the device yet");
    else if (!port_.host().synced(sb::RosserialPort::now())) s.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no time request lately");
    else s.summary(diagnostic_msgs::DiagnosticStatus::OK, "connected");
    s.add("frames", c.line.frames);
    s.add("checksum errors", c.line.checksum_errors + c.line.length_errors);
    s.add("resyncs", c.line.resyncs);
    s.add("drops", c.line.oversize + c.refused_out + c.unknown_topic);
    s.add("skipped bytes", c.line.skipped_bytes);
    s.add("reconnects", port_.link().reconnects());
    s.add("messages in", c.messages_in);
    s.add("messages out", c.messages_out);
    s.add("time requests", c.time_requests);
    s.add("parameter requests", c.param_requests);
    s.add("renegotiations", c.renegotiations);
    s.add("refused out", c.refused_out);
  }

  ros::NodeHandle nh_, pnh_;
  std::string port_name_;
  ros::WallTime opened_at_;
  bool first_frame_logged_ = false;
  std::map<uint16_t, ros::Publisher> pubs_;
  std::map<std::string, ros::Subscriber> subs_;
  std::vector<ros::Subscriber> retired_;  // dropped topics' subscriptions, destroyed outside the port's lock
  struct Refusals {
    uint64_t since = 0;
    ros::WallTime logged;
  };
  std::map<std::string, Refusals> refusals_;  // by topic; touched with the port's lock held
  fleet_mapping::ros_conv::DeviceServices services_;
  sb::RosserialPort port_;  // after what its callbacks use
  diagnostic_updater::Updater updater_;
  ros::WallTimer timer_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "serial_bridge");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  SerialBridge bridge{ros::NodeHandle(), ros::NodeHandle("~")};
  ros::waitForShutdown();
  return 0;
}
