// The shared rosserial wire header: fixed byte vectors, payloads byte-identical to roscpp's serialisation,
// and a parser that loses only the frames that were damaged.
#include <gtest/gtest.h>
#include <ros/message_traits.h>
#include <ros/serialization.h>
#include <std_msgs/Float32.h>
#include <std_msgs/String.h>
#include <std_msgs/Time.h>
#include <std_msgs/UInt16MultiArray.h>
#include <std_msgs/UInt8.h>

#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "helpers/wire_helpers.h"

namespace {

using fm_test::Bytes;
using fm_test::frame;

template <class M>
Bytes roscpp(const M& m) {
  Bytes out(ros::serialization::serializationLength(m));
  ros::serialization::OStream s(out.data(), static_cast<uint32_t>(out.size()));
  ros::serialization::serialize(s, m);
  return out;
}

using Collector = fm_test::FrameCollector;

Bytes operator+(Bytes a, const Bytes& b) { return a.insert(a.end(), b.begin(), b.end()), a; }

}  // namespace

TEST(WireProtocol, FixedFramesMatchTheProtocol) {
  EXPECT_EQ(frame(RSW_ID_PUBLISHER, {}), (Bytes{0xFF, 0xFE, 0x00, 0x00, 0xFF, 0x00, 0x00, 0xFF}));  // request topics
  // std_msgs/Float32 1.5 on topic 100: length checksum 255 - 4, checksum 255 - (100 + 0xC0 + 0x3F) % 256
  EXPECT_EQ(frame(100, {0x00, 0x00, 0xC0, 0x3F}), (Bytes{0xFF, 0xFE, 0x04, 0x00, 0xFB, 0x64, 0x00, 0x00, 0x00, 0xC0, 0x3F, 0x9C}));
  EXPECT_EQ(rsw_length_checksum(0x0123), 255 - 0x24);
  uint8_t small[10];
  const uint8_t five[5] = {1, 2, 3, 4, 5};
  EXPECT_EQ(rsw_encode(small, sizeof small, 100, five, 3), 0u);  // 11 bytes do not fit in 10
  EXPECT_EQ(rsw_encode(small, sizeof small, 100, five, 2), 10u);
}

TEST(WireProtocol, PayloadsAreByteIdenticalToRoscpp) {
  uint8_t buf[128];
  rsw_writer w = rsw_writer_on(buf, sizeof buf);
  rsw_put_f32(&w, -0.37f);
  std_msgs::Float32 f;
  f.data = -0.37f;
  EXPECT_EQ(Bytes(buf, buf + w.len), roscpp(f));

  w = rsw_writer_on(buf, sizeof buf);
  rsw_put_u8(&w, 200);
  std_msgs::UInt8 u;
  u.data = 200;
  EXPECT_EQ(Bytes(buf, buf + w.len), roscpp(u));

  w = rsw_writer_on(buf, sizeof buf);
  rsw_put_string(&w, "failsafe: no speed for 250 ms");
  std_msgs::String text;
  text.data = "failsafe: no speed for 250 ms";
  EXPECT_EQ(Bytes(buf, buf + w.len), roscpp(text));

  w = rsw_writer_on(buf, sizeof buf);
  rsw_put_time(&w, 1797300000u, 123456789u);
  std_msgs::Time t;
  t.data = ros::Time(1797300000u, 123456789u);
  EXPECT_EQ(Bytes(buf, buf + w.len), roscpp(t));

  w = rsw_writer_on(buf, sizeof buf);
  const uint16_t rc[4] = {1000, 1500, 2000, 0};
  rsw_put_u16_array(&w, rc, 4);
  std_msgs::UInt16MultiArray a;
  a.data = {1000, 1500, 2000, 0};
  EXPECT_EQ(Bytes(buf, buf + w.len), roscpp(a));
  EXPECT_TRUE(w.ok);
}

TEST(WireProtocol, Md5SumsAreRoscpps) {
  EXPECT_STREQ(RSW_MD5_FLOAT32, ros::message_traits::MD5Sum<std_msgs::Float32>::value());
  EXPECT_STREQ(RSW_MD5_UINT8, ros::message_traits::MD5Sum<std_msgs::UInt8>::value());
  EXPECT_STREQ(RSW_MD5_STRING, ros::message_traits::MD5Sum<std_msgs::String>::value());
  EXPECT_STREQ(RSW_MD5_TIME, ros::message_traits::MD5Sum<std_msgs::Time>::value());
  EXPECT_STREQ(RSW_MD5_UINT16_MULTI_ARRAY, ros::message_traits::MD5Sum<std_msgs::UInt16MultiArray>::value());
}

TEST(WireProtocol, TopicInfoRoundTripsAndStartsAsRosserialWritesIt) {
  uint8_t buf[160];
  rsw_writer w = rsw_writer_on(buf, sizeof buf);
  rsw_put_topic_info(&w, 100, "robot/motor/left/speed", "std_msgs/Float32", RSW_MD5_FLOAT32, 64);
  ASSERT_TRUE(w.ok);
  EXPECT_EQ(Bytes(buf, buf + 6), (Bytes{0x64, 0x00, 22, 0, 0, 0}));  // id 100, then the name's uint32 length
  rsw_reader r = rsw_reader_on(buf, w.len);
  char name[64], type[64], md5[40];
  EXPECT_EQ(rsw_get_u16(&r), 100u);
  rsw_get_string(&r, name, sizeof name), rsw_get_string(&r, type, sizeof type), rsw_get_string(&r, md5, sizeof md5);
  EXPECT_EQ(rsw_get_i32(&r), 64);
  EXPECT_TRUE(rsw_read_whole(&r));
  EXPECT_STREQ(name, "robot/motor/left/speed");
  EXPECT_STREQ(type, "std_msgs/Float32");
  EXPECT_STREQ(md5, RSW_MD5_FLOAT32);
  r = rsw_reader_on(buf, w.len);  // a string longer than the room for it fails the reader, it does not overflow
  rsw_get_u16(&r), rsw_get_string(&r, name, 8);
  EXPECT_FALSE(r.ok);
  r = rsw_reader_on(buf, 3);  // truncated
  rsw_get_u16(&r), rsw_get_u32(&r);
  EXPECT_FALSE(r.ok);
}

TEST(WireParser, GarbageBetweenFramesIsSkipped) {
  Collector c(128);
  c.feed(Bytes{0x00, 0x12, 0xFE, 0xFF} + frame(100, {1, 2, 3}) + Bytes{0xFF, 0x00, 0x55} + frame(101, {}));
  ASSERT_EQ(c.got.size(), 2u);
  EXPECT_EQ(c.got[0].topic, 100u);
  EXPECT_EQ(c.got[0].payload, (Bytes{1, 2, 3}));
  EXPECT_EQ(c.got[1].topic, 101u);
  EXPECT_EQ(c.parser.count.frames, 2u);
  EXPECT_GT(c.parser.count.skipped_bytes, 0u);
}

TEST(WireParser, ACorruptByteLosesOnlyItsOwnFrame) {
  Collector c(128);
  Bytes bad = frame(101, {9, 9, 9, 9});
  bad[8] ^= 0x10;
  c.feed(frame(100, {1}) + bad + frame(102, {2}));
  ASSERT_EQ(c.got.size(), 2u);
  EXPECT_EQ(c.got[0].topic, 100u);
  EXPECT_EQ(c.got[1].topic, 102u);
  EXPECT_EQ(c.parser.count.checksum_errors, 1u);
}

// A frame cut short (the line dropped bytes) swallows the start of the next as its payload; the next must
// still come out, found by searching the bad frame's bytes again. A per-byte state machine loses it.
TEST(WireParser, AFrameThatStartedInsideABrokenOneIsFound) {
  Collector c(128);
  const Bytes cut = frame(101, Bytes(20, 7));
  c.feed(Bytes(cut.begin(), cut.begin() + 12) + frame(102, {4, 5, 6}) + frame(103, {}));
  ASSERT_EQ(c.got.size(), 2u);
  EXPECT_EQ(c.got[0].topic, 102u);
  EXPECT_EQ(c.got[0].payload, (Bytes{4, 5, 6}));
  EXPECT_EQ(c.got[1].topic, 103u);
  Bytes bad_length = frame(104, {1, 2});
  bad_length[3] = 0x40;  // length and its checksum disagree
  c.feed(bad_length + frame(105, {3}));
  ASSERT_EQ(c.got.size(), 3u);
  EXPECT_EQ(c.got[2].topic, 105u);
  EXPECT_GE(c.parser.count.resyncs, 2u);
}

TEST(WireParser, OversizeFramesAreSkippedAndCountedNotFatal) {
  Collector c(64);
  c.feed(frame(100, Bytes(200, 0xAB)) + frame(101, {1, 2}));
  ASSERT_EQ(c.got.size(), 1u);
  EXPECT_EQ(c.got[0].topic, 101u);
  EXPECT_EQ(c.parser.count.oversize, 1u);
}

TEST(WireParser, ATruncatedFrameDeliversNothingAndAResetStartsAfresh) {
  Collector c(64);
  const Bytes f = frame(100, {1, 2, 3, 4});
  c.feed(Bytes(f.begin(), f.begin() + 7));
  EXPECT_TRUE(c.got.empty());
  rsw_parser_reset(&c.parser);
  c.feed(f);
  ASSERT_EQ(c.got.size(), 1u);
  EXPECT_EQ(c.got[0].payload, (Bytes{1, 2, 3, 4}));
}

// 400 random frames, every fifth with one byte changed or dropped: every intact frame comes out, in order.
// One in three payload bytes is 0xFF, so many a dropped byte is a 0xFF right before the next frame's 0xFF
// sync: rosserial's checksum passes such a frame and the next one is lost with it; here neither happens.
TEST(WireParser, RandomDamageLosesOnlyTheDamagedFrames) {
  std::mt19937 rng(7);
  Collector c(300);
  Bytes line;
  std::vector<uint16_t> intact;
  for (uint16_t k = 0; k < 400; ++k) {
    Bytes payload(rng() % 60);
    for (auto& b : payload) b = static_cast<uint8_t>(rng() % 3 == 0 ? 0xFF : rng());  // sync bytes inside too
    Bytes f = frame(static_cast<uint16_t>(100 + k), payload);
    if (k % 5 == 4) {
      const size_t at = rng() % f.size();
      if (rng() % 2) f[at] ^= static_cast<uint8_t>(1 + rng() % 255);
      else f.erase(f.begin() + static_cast<long>(at));
    } else {
      intact.push_back(static_cast<uint16_t>(100 + k));
    }
    line = line + f;
  }
  c.feed(line);
  size_t next = 0, extra = 0;
  for (const auto& r : c.got) {
    while (next < intact.size() && intact[next] < r.topic) ADD_FAILURE() << "lost intact frame " << intact[next++];
    if (next < intact.size() && r.topic == intact[next]) ++next;
    else ++extra;
  }
  EXPECT_EQ(next, intact.size()) << "intact frames lost";
  EXPECT_LE(extra, 2u) << "damaged frames delivered";  // other damage passes 1 in 256 of the 80
  std::printf("%zu intact frames delivered of %zu, %zu damaged ones passed the checksum, %u resyncs\n", next,
              intact.size(), extra, static_cast<unsigned>(c.parser.count.resyncs));
}
// The failure rosserial's checksum cannot see, alone: a payload 0xFF lost right before the next frame.
TEST(WireParser, AFrameShortOfA0xFFIsNotTakenAndTheNextOneIsKept) {
  Collector c(64);
  Bytes damaged = frame(100, {1, 0xFF, 2});
  damaged.erase(damaged.begin() + 8);  // the 0xFF
  c.feed(damaged + frame(101, {3}));
  ASSERT_EQ(c.got.size(), 1u);
  EXPECT_EQ(c.got[0].topic, 101u);
  // A frame whose real checksum is 0xFF waits for one byte, then goes out (or at a flush, the line quiet).
  Bytes ends_in_ff;
  for (uint8_t v = 0; v < 255 && ends_in_ff.empty(); ++v)
    if (frame(102, {v}).back() == 0xFF) ends_in_ff = frame(102, {v});
  ASSERT_FALSE(ends_in_ff.empty());
  c.feed(ends_in_ff);
  EXPECT_EQ(c.got.size(), 1u);
  rsw_parser_flush(&c.parser);
  ASSERT_EQ(c.got.size(), 2u);
  EXPECT_EQ(c.got[1].topic, 102u);
  c.feed(ends_in_ff + frame(103, {}));
  ASSERT_EQ(c.got.size(), 4u);
  EXPECT_EQ(c.got[3].topic, 103u);
}
