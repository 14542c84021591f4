// libFuzzer target for the frame parser (firmware/protocol/rosserial_wire.h): any bytes, in any split, must
// never read or write outside the parser's buffer (AddressSanitizer watches), and every frame it delivers must
// be one that re-encodes to a frame with a valid checksum and fits the buffer. The first input byte picks the
// buffer size, so small buffers (the firmware's) and oversize frames are covered.
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "rosserial_wire.h"

namespace {

struct Check {
  uint16_t cap;
  uint32_t delivered;
};

void onFrame(void* context, uint16_t topic, const uint8_t* payload, uint16_t len) {
  Check* c = static_cast<Check*>(context);
  if (len + RSW_OVERHEAD > c->cap) abort();  // a frame larger than the buffer was delivered
  uint8_t again[512 + RSW_OVERHEAD];
  const uint16_t n = rsw_encode(again, sizeof again, topic, payload, len);
  if (n != len + RSW_OVERHEAD || again[n - 1] != rsw_checksum(topic, payload, len)) abort();
  ++c->delivered;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  Check check = {static_cast<uint16_t>(RSW_OVERHEAD + data[0] * 2u), 0};  // 8..518 bytes
  uint8_t* buf = static_cast<uint8_t*>(malloc(check.cap));  // exactly cap: ASan sees any overrun
  rsw_parser p;
  rsw_parser_init(&p, buf, check.cap, &onFrame, &check);
  for (size_t i = 1; i < size; ++i) {
    rsw_feed(&p, data[i]);
    if (data[i] == 0x5A && (i & 7) == 0) rsw_parser_flush(&p);  // quiet lines now and then
  }
  rsw_parser_flush(&p);
  if (check.delivered != p.count.frames) abort();  // every counted frame went to the callback
  free(buf);
  return 0;
}
