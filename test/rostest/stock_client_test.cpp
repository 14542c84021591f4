// A stock rosserial client (rosserial_client's rules) emulated on a pty against serial_bridge_node: it announces a
// publisher and a subscriber with a 64-byte buffer, asks for the time every 2.5 s and for its private parameter
// ~gain. The bridge must keep the session for 15 s, answer ~gain, deliver a 64-byte String payload and refuse
// (and log) a 65-byte one.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <rosgraph_msgs/Log.h>
#include <std_msgs/String.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "helpers/wire_helpers.h"
#include "rostest_helpers.h"

namespace {

constexpr uint16_t kOut = 100, kIn = 101;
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

 private:
  void send(uint16_t topic, const fm_test::Bytes& payload) {
    const fm_test::Bytes f = fm_test::frame(topic, payload);
    if (write(master_, f.data(), f.size()) != static_cast<ssize_t>(f.size())) ADD_FAILURE() << "pty write failed";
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
    }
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

}  // namespace

TEST(StockClient, SyncsParametersAndTheBufferRule) {
  ros::NodeHandle nh, pnh("~");
  std::string pty;
  ASSERT_TRUE(pnh.getParam("pty", pty));
  StockClient client(pty);
  ASSERT_TRUE(client.ok()) << "no pty";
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
  const ros::WallTime start = ros::WallTime::now();
  auto now = [&] { return (ros::WallTime::now() - start).toSec(); };
  auto run = [&](const std::function<bool()>& done, double seconds) {
    return fm_rostest::spinUntil([&] { client.poll(now()); return done(); }, seconds);
  };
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

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "stock_client_test");
  return RUN_ALL_TESTS();
}
