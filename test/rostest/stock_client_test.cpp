// A stock rosserial client (rosserial_client's rules) emulated on a pty against serial_bridge_node: it announces a
// publisher and a subscriber with a 64-byte buffer, asks for the time every 2.5 s and for its private parameter
// ~gain. The bridge must keep the session for 15 s, answer ~gain, deliver a 64-byte String payload and refuse
// (and log) a 65-byte one. Services both ways: the client serves stock/set (std_srvs/SetBool), answered on
// ROS through the bridge, and calls stock/trigger (std_srvs/Trigger), served on ROS by this test; a device that
// does not answer makes the ROS call fail after the bridge's timeout instead of hanging it.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <rosgraph_msgs/Log.h>
#include <std_msgs/String.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <string>
#include <thread>

#include "helpers/wire_helpers.h"
#include "rostest_helpers.h"

namespace {

constexpr uint16_t kOut = 100, kIn = 101;
constexpr uint16_t kSetRequests = 102, kSetResponses = 103, kTriggerRequests = 104, kTriggerResponses = 105;
constexpr int32_t kBuffer = 64;

class StockClient {
 public:
  explicit StockClient(const std::string& link) : master_(posix_openpt(O_RDWR | O_NOCTTY)), frames_(4096) {
    if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0) return;
    unlink(link.c_str());
    ok_ = symlink(ptsname(master_), link.c_str()) == 0;
    link_ = link;
  }
  ~StockClient() {
    if (!link_.empty()) unlink(link_.c_str());
    if (master_ >= 0) close(master_);
  }
  bool ok() const { return ok_; }

  // Reads what the bridge sent and answers as rosserial_client does; asks for the time every 2.5 s.
  void poll(double now) {
    pollfd p{master_, POLLIN, 0};
    while (::poll(&p, 1, 0) > 0) {
      uint8_t buf[512];
      const ssize_t n = read(master_, buf, sizeof buf);
      if (n <= 0) break;
      frames_.feed(buf, static_cast<size_t>(n));
    }
    rsw_parser_flush(&frames_.parser);
    for (; seen_ < frames_.got.size(); ++seen_) onFrame(frames_.got[seen_]);
    if (negotiated_ && now - last_time_request_ >= 2.5) send(RSW_ID_TIME, fm_test::Bytes(8, 0)), last_time_request_ = now;
  }
  void callTrigger() { send(kTriggerRequests, {}); }  // std_srvs/Trigger's request is empty
  void askParameter(const char* name) {
    uint8_t b[64];
    rsw_writer w = rsw_writer_on(b, sizeof b);
    rsw_put_string(&w, name);
    send(RSW_ID_PARAMETER_REQUEST, fm_test::Bytes(b, b + w.len));
  }

  bool negotiated_ = false;
  int time_replies = 0;
  std::vector<int32_t> param_ints;
  bool param_answered = false;
  std::vector<size_t> received;  // payload sizes on kIn
  bool answer_set = true;        // false: stock/set requests go unanswered
  int set_requests = 0;
  std::string trigger_message;   // the last stock/trigger response's message, "" before one
  bool trigger_success = false;

 private:
  void send(uint16_t topic, const fm_test::Bytes& payload) {
    const fm_test::Bytes f = fm_test::frame(topic, payload);
    if (write(master_, f.data(), f.size()) != static_cast<ssize_t>(f.size())) ADD_FAILURE() << "pty write failed";
  }
  template <class M>
  void announce(uint16_t kind, uint16_t id, const char* name, const char* type) {
    announce(kind, id, name, type, ros::message_traits::md5sum<M>());
  }
  void announce(uint16_t kind, uint16_t id, const char* name, const char* type, const char* md5) {
    uint8_t b[200];
    rsw_writer w = rsw_writer_on(b, sizeof b);
    rsw_put_topic_info(&w, id, name, type, md5, kBuffer);
    send(kind, fm_test::Bytes(b, b + w.len));
  }
  void onFrame(const fm_test::Received& r) {
    if (r.topic == RSW_ID_PUBLISHER && r.payload.empty()) {  // the host asks for topics
      announce(RSW_ID_PUBLISHER, kOut, "stock/out", "std_msgs/UInt8", RSW_MD5_UINT8);
      announce(RSW_ID_SUBSCRIBER, kIn, "stock/in", "std_msgs/String", RSW_MD5_STRING);
      // a ServiceServer's halves (ros_lib: request subscriber, response publisher), then a ServiceClient's
      announce<std_srvs::SetBoolRequest>(RSW_ID_SERVICE_SERVER + RSW_ID_SUBSCRIBER, kSetRequests, "stock/set", "std_srvs/SetBool");
      announce<std_srvs::SetBoolResponse>(RSW_ID_SERVICE_SERVER + RSW_ID_PUBLISHER, kSetResponses, "stock/set", "std_srvs/SetBool");
      announce<std_srvs::TriggerRequest>(RSW_ID_SERVICE_CLIENT + RSW_ID_PUBLISHER, kTriggerRequests, "stock/trigger", "std_srvs/Trigger");
      announce<std_srvs::TriggerResponse>(RSW_ID_SERVICE_CLIENT + RSW_ID_SUBSCRIBER, kTriggerResponses, "stock/trigger", "std_srvs/Trigger");
      negotiated_ = true;
    } else if (r.topic == RSW_ID_TIME) {
      ++time_replies;
    } else if (r.topic == RSW_ID_PARAMETER_REQUEST) {
      rsw_reader rd = rsw_reader_on(r.payload.data(), static_cast<uint16_t>(r.payload.size()));
      const uint32_t n = rsw_get_u32(&rd);
      for (uint32_t i = 0; i < n && rd.ok; ++i) param_ints.push_back(rsw_get_i32(&rd));
      param_answered = rd.ok;
    } else if (r.topic == kIn) {
      received.push_back(r.payload.size());
    } else if (r.topic == kSetRequests && r.payload.size() == 1) {
      ++set_requests;
      if (answer_set) respondToSet(r.payload[0] != 0);
    } else if (r.topic == kTriggerResponses) {
      rsw_reader rd = rsw_reader_on(r.payload.data(), static_cast<uint16_t>(r.payload.size()));
      trigger_success = rsw_get_u8(&rd) != 0;
      char text[64];
      rsw_get_string(&rd, text, sizeof text);
      if (rd.ok) trigger_message = text;
    }
  }
  void respondToSet(bool on) {  // SetBool's response: success, message
    uint8_t b[32];
    rsw_writer w = rsw_writer_on(b, sizeof b);
    rsw_put_u8(&w, on ? 1 : 0);
    rsw_put_string(&w, on ? "on" : "off");
    send(kSetResponses, fm_test::Bytes(b, b + w.len));
  }

  int master_;
  bool ok_ = false;
  std::string link_;
  fm_test::FrameCollector frames_;
  size_t seen_ = 0;
  double last_time_request_ = -1e9;
};

std_msgs::String ofPayload(size_t bytes) {  // a String whose serialised size is bytes (4 of them the length)
  std_msgs::String s;
  s.data.assign(bytes - 4, 'x');
  return s;
}

// The client on the test's pty (~pty), and a spin that keeps it answering.
class OnThePty : public ::testing::Test {
 protected:
  OnThePty() : client(ros::NodeHandle("~").param<std::string>("pty", "")), start(ros::WallTime::now()) {}
  void SetUp() override { ASSERT_TRUE(client.ok()) << "no pty (~pty not set?)"; }
  double now() const { return (ros::WallTime::now() - start).toSec(); }
  bool run(const std::function<bool()>& done, double seconds) {
    return fm_rostest::spinUntil([&] { client.poll(now()); return done(); }, seconds);
  }
  ros::NodeHandle nh;
  StockClient client;
  ros::WallTime start;
};

}  // namespace

TEST_F(OnThePty, SyncsParametersAndTheBufferRule) {
  std::vector<std::string> errors;
  std::string renegotiations;
  ros::Subscriber logs = nh.subscribe<rosgraph_msgs::Log>("/rosout", 50, [&](const rosgraph_msgs::Log::ConstPtr& m) {
    if (m->level >= rosgraph_msgs::Log::ERROR) errors.push_back(m->msg);
  });
  ros::Subscriber diag = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
    for (const auto& s : m->status)
      for (const auto& kv : s.values)
        if (kv.key == "renegotiations") renegotiations = kv.value;
  });
  ros::Publisher in = nh.advertise<std_msgs::String>("/stock/in", 5);
  ASSERT_TRUE(run([&] { return client.negotiated_; }, 10.0)) << "the bridge never asked for topics";
  ASSERT_TRUE(run([&] { return in.getNumSubscribers() > 0; }, 5.0)) << "the bridge did not subscribe stock/in";
  client.askParameter("~gain");
  ASSERT_TRUE(run([&] { return client.param_answered; }, 3.0)) << "~gain not answered (the bridge may have died)";
  ASSERT_EQ(client.param_ints.size(), 1u);
  EXPECT_EQ(client.param_ints[0], 7);
  in.publish(ofPayload(kBuffer));
  EXPECT_TRUE(run([&] { return !client.received.empty(); }, 3.0)) << "a payload of exactly buffer_size was not delivered";
  ASSERT_TRUE(run([&] { return logs.getNumPublishers() > 0; }, 5.0)) << "not connected to /rosout";
  in.publish(ofPayload(kBuffer + 1));
  run([&] { return false; }, 1.0);
  EXPECT_EQ(client.received.size(), 1u) << "a payload one byte over buffer_size was sent";
  run([&] { return false; }, 15.0 - now());  // the time asked every 2.5 s: the session holds
  EXPECT_GE(client.time_replies, 5);
  EXPECT_EQ(renegotiations, "0") << "the bridge dropped the session";
  const bool logged = std::any_of(errors.begin(), errors.end(), [](const std::string& e) { return e.find("not sent") != std::string::npos; });
  EXPECT_TRUE(logged) << "the refusal was not logged";
}

// After the first test: this one opens the pty anew and the bridge reopens it.
TEST_F(OnThePty, ServicesGoBothWays) {
  ASSERT_TRUE(run([&] { return client.negotiated_ && ros::service::exists("/stock/set", false); }, 10.0))
      << "the device's service server was not advertised";
  // a ROS call of the device's service, answered by the device
  auto callSet = [&](bool data, std_srvs::SetBool& srv) {
    srv.request.data = data;
    std::atomic<bool> done{false}, ok{false};
    std::thread caller([&] { ok = ros::service::call("/stock/set", srv), done = true; });
    run([&] { return done.load(); }, 8.0);
    caller.join();
    return ok.load();
  };
  std_srvs::SetBool set;
  ASSERT_TRUE(callSet(true, set)) << "the call through the bridge failed";
  EXPECT_TRUE(set.response.success);
  EXPECT_EQ(set.response.message, "on");
  ASSERT_TRUE(callSet(false, set));
  EXPECT_FALSE(set.response.success);
  EXPECT_EQ(set.response.message, "off");
  // the device calls a ROS service
  const boost::function<bool(std_srvs::Trigger::Request&, std_srvs::Trigger::Response&)> fire =
      [](std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
        res.success = true, res.message = "fired";
        return true;
      };
  ros::ServiceServer trigger = nh.advertiseService("/stock/trigger", fire);
  client.callTrigger();
  EXPECT_TRUE(run([&] { return !client.trigger_message.empty(); }, 5.0)) << "the device's call was not answered";
  EXPECT_TRUE(client.trigger_success);
  EXPECT_EQ(client.trigger_message, "fired");
  // a device that does not answer: the ROS call fails (the bridge waits its service_timeout, 1 s here)
  client.answer_set = false;
  const int asked = client.set_requests;
  EXPECT_FALSE(callSet(true, set)) << "an unanswered call succeeded";
  EXPECT_EQ(client.set_requests, asked + 1) << "the request did not reach the device";
  client.answer_set = true;
  EXPECT_TRUE(callSet(true, set)) << "the service did not recover after an unanswered call";
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "stock_client_test");
  return RUN_ALL_TESTS();
}
