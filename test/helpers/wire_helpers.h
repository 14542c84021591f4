#pragma once
// Test helpers around the shared rosserial wire header: a whole frame as bytes, a Float32 payload, and a
// collector that parses a byte stream and keeps every frame delivered.
#include <cstdint>
#include <vector>

#include "rosserial_wire.h"

namespace fm_test {

using Bytes = std::vector<uint8_t>;

inline Bytes frame(uint16_t topic, const Bytes& payload) {
  Bytes out(payload.size() + RSW_OVERHEAD);
  out.resize(rsw_encode(out.data(), static_cast<uint16_t>(out.size()), topic, payload.data(), static_cast<uint16_t>(payload.size())));
  return out;
}

inline Bytes f32(float v) {
  uint8_t b[4];
  rsw_writer w = rsw_writer_on(b, 4);
  rsw_put_f32(&w, v);
  return Bytes(b, b + 4);
}

struct Received {
  uint16_t topic;
  Bytes payload;
};

// A parser with a buffer of cap bytes that collects what it delivers (no flush: the caller decides).
struct FrameCollector {
  explicit FrameCollector(uint16_t cap = 256) : buf(cap) { rsw_parser_init(&parser, buf.data(), cap, &FrameCollector::onFrame, this); }
  FrameCollector(const FrameCollector&) = delete;  // the parser points at this object
  static void onFrame(void* self, uint16_t topic, const uint8_t* payload, uint16_t len) {
    static_cast<FrameCollector*>(self)->got.push_back({topic, Bytes(payload, payload + len)});
  }
  void feed(const uint8_t* data, size_t n) {
    for (size_t i = 0; i < n; ++i) rsw_feed(&parser, data[i]);
  }
  void feed(const Bytes& bytes) { feed(bytes.data(), bytes.size()); }
  size_t count(uint16_t topic) const {
    size_t n = 0;
    for (const auto& r : got) n += r.topic == topic;
    return n;
  }
  Bytes buf;
  rsw_parser parser;
  std::vector<Received> got;
};

}  // namespace fm_test
