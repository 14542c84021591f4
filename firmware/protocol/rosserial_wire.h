/* The rosserial wire protocol, revision 2 (ROS Groovy to Noetic), shared by the firmware and the laptop
 * bridge: frame encoding, an incremental frame parser that resynchronises inside a bad frame, and
 * roscpp-identical little-endian serialisation of the message types the robot uses. C99 / C++, <stdint.h>
 * only: no heap, no exceptions, no standard library (avr-g++ has none).
 *
 * Frame: 0xFF 0xFE | length (uint16 LE) | length checksum | topic id (uint16 LE) | payload | checksum
 *   length checksum = 255 - ((len_lo + len_hi) % 256)
 *   checksum        = 255 - ((id_lo + id_hi + sum of payload bytes) % 256)
 * docs/wire_protocol.md has the frame table and the negotiation. */
#ifndef FLEET_MAPPING_ROSSERIAL_WIRE_H
#define FLEET_MAPPING_ROSSERIAL_WIRE_H

#include <stdint.h>

#define RSW_SYNC 0xFFu
#define RSW_PROTOCOL_V2 0xFEu
#define RSW_HEADER_BYTES 7u   /* sync, version, length (2), length checksum, topic id (2) */
#define RSW_OVERHEAD 8u       /* the header and the final checksum */

/* Reserved topic ids (rosserial_msgs/TopicInfo). User topics start at 100. */
enum {
  RSW_ID_PUBLISHER = 0,         /* device -> host: TopicInfo of a device publisher; host -> device (empty): request topics */
  RSW_ID_SUBSCRIBER = 1,        /* device -> host: TopicInfo of a device subscriber */
  RSW_ID_SERVICE_SERVER = 2,
  RSW_ID_SERVICE_CLIENT = 4,
  RSW_ID_PARAMETER_REQUEST = 6,
  RSW_ID_LOG = 7,               /* device -> host: rosserial_msgs/Log */
  RSW_ID_TIME = 10,             /* both ways: std_msgs/Time (device asks, host answers with its clock) */
  RSW_ID_TX_STOP = 11,          /* host -> device: the host is going away */
  RSW_FIRST_USER_ID = 100
};

static inline uint8_t rsw_length_checksum(uint16_t len) {
  return (uint8_t)(255u - (((len & 0xFFu) + (len >> 8)) % 256u));
}

static inline uint8_t rsw_checksum(uint16_t topic, const uint8_t* payload, uint16_t len) {
  uint32_t sum = (topic & 0xFFu) + (topic >> 8);
  for (uint16_t i = 0; i < len; ++i) sum += payload[i];
  return (uint8_t)(255u - (sum % 256u));
}

/* Writes one frame into out (capacity cap); returns its size, or 0 when it does not fit. */
static inline uint16_t rsw_encode(uint8_t* out, uint16_t cap, uint16_t topic, const uint8_t* payload, uint16_t len) {
  if ((uint32_t)len + RSW_OVERHEAD > cap) return 0;
  out[0] = RSW_SYNC, out[1] = RSW_PROTOCOL_V2;
  out[2] = (uint8_t)(len & 0xFFu), out[3] = (uint8_t)(len >> 8), out[4] = rsw_length_checksum(len);
  out[5] = (uint8_t)(topic & 0xFFu), out[6] = (uint8_t)(topic >> 8);
  for (uint16_t i = 0; i < len; ++i) out[RSW_HEADER_BYTES + i] = payload[i];
  out[RSW_HEADER_BYTES + len] = rsw_checksum(topic, payload, len);
  return (uint16_t)(len + RSW_OVERHEAD);
}

/* ---- the parser ---------------------------------------------------------------------------------- */

typedef enum {
  RSW_NOTHING = 0,        /* the byte was taken; no frame ended */
  RSW_FRAME,              /* a whole, valid frame went to on_frame */
  RSW_BAD_LENGTH,         /* the length checksum failed */
  RSW_BAD_CHECKSUM,       /* the payload checksum failed */
  RSW_OVERSIZE,           /* a valid header announced more than the buffer holds: that frame is skipped */
  RSW_WRONG_VERSION       /* 0xFF then neither 0xFE nor 0xFF: another protocol revision, or noise */
} rsw_event;

typedef struct {
  uint32_t frames, length_errors, checksum_errors, oversize, wrong_version, resyncs, skipped_bytes;
} rsw_counters;

/* Called for each valid frame; payload is valid during the call only. */
typedef void (*rsw_frame_fn)(void* context, uint16_t topic, const uint8_t* payload, uint16_t len);

/* buf holds a whole frame (header, payload, checksum): its capacity bounds the payload. The bytes of a bad
 * frame after its first are searched again for a frame start, so a frame that began inside a corrupt one
 * is not lost.
 *
 * rosserial's checksum cannot see one failure: a frame that lost a 0xFF payload byte takes the next frame's
 * 0xFF sync as its checksum, and that checksum always adds up (it is off by exactly the lost 0xFF). So a
 * frame whose checksum byte is 0xFF is held until the next byte: 0xFE means the 0xFF was a sync (the frame
 * is dropped, the next one goes on); anything else delivers it. rsw_parser_flush delivers a held frame when
 * the line has gone quiet. */
typedef struct {
  uint8_t* buf;
  uint16_t cap, have, need;  /* bytes held; bytes the frame in progress needs in all */
  uint16_t skip;             /* bytes of an oversize frame still to skip */
  uint8_t held;              /* a frame ending in 0xFF waits in buf[0, have) for the next byte */
  rsw_frame_fn on_frame;
  void* context;
  rsw_counters count;
} rsw_parser;

static inline void rsw_parser_init(rsw_parser* p, uint8_t* buf, uint16_t cap, rsw_frame_fn on_frame, void* context) {
  rsw_counters zero = {0, 0, 0, 0, 0, 0, 0};
  p->buf = buf, p->cap = cap, p->have = 0, p->need = RSW_HEADER_BYTES, p->skip = 0, p->held = 0;
  p->on_frame = on_frame, p->context = context, p->count = zero;
}

/* Forgets a partial frame (after a gap on the line, or a reconnect). */
static inline void rsw_parser_reset(rsw_parser* p) { p->have = 0, p->need = RSW_HEADER_BYTES, p->skip = 0, p->held = 0; }

/* Delivers the frame in buf[0, have) and starts afresh. */
static inline void rsw_deliver(rsw_parser* p) {
  const uint16_t len = (uint16_t)(p->have - RSW_OVERHEAD), topic = (uint16_t)(p->buf[5] | (p->buf[6] << 8));
  p->have = 0, p->need = RSW_HEADER_BYTES, p->held = 0, ++p->count.frames;
  if (p->on_frame) p->on_frame(p->context, topic, p->buf + RSW_HEADER_BYTES, len);
}

/* The line went quiet: a held frame is delivered. */
static inline void rsw_parser_flush(rsw_parser* p) {
  if (p->held) rsw_deliver(p);
}

/* One byte into the frame in progress. A bad frame's bytes stay in buf[0, have) for the search. */
static inline rsw_event rsw_step(rsw_parser* p, uint8_t b) {
  if (p->held) {
    if (b != RSW_PROTOCOL_V2) {
      rsw_deliver(p);
      (void)rsw_step(p, b);  /* b starts whatever comes next (with nothing held, it cannot fail) */
      return RSW_FRAME;
    }
    p->held = 0, ++p->count.checksum_errors, ++p->count.resyncs;  /* its "checksum" was the next sync */
    p->buf[0] = RSW_SYNC, p->buf[1] = RSW_PROTOCOL_V2, p->have = 2, p->need = RSW_HEADER_BYTES;
    return RSW_BAD_CHECKSUM;
  }
  if (p->skip) return --p->skip, RSW_NOTHING;
  if (p->have == 0) {
    if (b == RSW_SYNC) p->buf[p->have++] = b;
    else ++p->count.skipped_bytes;
    return RSW_NOTHING;
  }
  if (p->have == 1 && b != RSW_PROTOCOL_V2) {
    if (b == RSW_SYNC) return RSW_NOTHING;  /* 0xFF 0xFF: the second may start the frame */
    p->have = 0, ++p->count.wrong_version;
    return RSW_WRONG_VERSION;
  }
  p->buf[p->have++] = b;
  if (p->have == 5) {
    const uint16_t len = (uint16_t)(p->buf[2] | (p->buf[3] << 8));
    if (rsw_length_checksum(len) != p->buf[4]) return ++p->count.length_errors, RSW_BAD_LENGTH;
    if ((uint32_t)len + RSW_OVERHEAD > p->cap) {
      p->have = 0, p->skip = (uint16_t)(len + 3u), ++p->count.oversize;  /* topic id, payload, checksum */
      return RSW_OVERSIZE;
    }
    p->need = (uint16_t)(len + RSW_OVERHEAD);
  }
  if (p->have < 5 || p->have < p->need) return RSW_NOTHING;
  const uint16_t len = (uint16_t)(p->need - RSW_OVERHEAD), topic = (uint16_t)(p->buf[5] | (p->buf[6] << 8));
  if (rsw_checksum(topic, p->buf + RSW_HEADER_BYTES, len) != p->buf[p->have - 1])
    return ++p->count.checksum_errors, RSW_BAD_CHECKSUM;
  if (p->buf[p->have - 1] == RSW_SYNC) return p->held = 1, RSW_NOTHING;  /* see above: wait for one more byte */
  rsw_deliver(p);
  return RSW_FRAME;
}

/* After a bad frame: its bytes but the first are fed again (in place: the bytes taken move down in buf,
 * never past the ones still to read). A candidate that fails in turn is dropped by its first byte and the
 * search goes on, so it ends within one buffer's worth of bytes. */
static inline void rsw_resync(rsw_parser* p) {
  uint16_t n = p->have, r = 1;
  ++p->count.resyncs;
  p->have = 0, p->need = RSW_HEADER_BYTES;
  while (r < n) {
    const uint8_t was_held = p->held;  /* a held frame refused by 0xFE has already restarted on it */
    const rsw_event e = rsw_step(p, p->buf[r++]);
    if (was_held || (e != RSW_BAD_LENGTH && e != RSW_BAD_CHECKSUM)) continue;
    ++p->count.resyncs;
    const uint16_t held = p->have;  /* the failed candidate: buf[0, held); unread: buf[r, n) */
    for (uint16_t k = 0; k < n - r; ++k) p->buf[held + k] = p->buf[r + k];
    n = (uint16_t)(held + (n - r)), r = 1;
    p->have = 0, p->need = RSW_HEADER_BYTES;
  }
}

/* Feeds one byte; frames go to on_frame. Returns what the byte did (the search after a bad frame may
 * deliver frames of its own). */
static inline rsw_event rsw_feed(rsw_parser* p, uint8_t b) {
  const uint8_t was_held = p->held;
  const rsw_event e = rsw_step(p, b);
  if ((e == RSW_BAD_LENGTH || e == RSW_BAD_CHECKSUM) && !was_held) rsw_resync(p);
  return e;
}

/* ---- payloads: roscpp's serialisation (little-endian; a string is a uint32 length and its bytes) ------- */

typedef struct {
  uint8_t* buf;
  uint16_t cap, len;
  uint8_t ok;  /* 0 once something did not fit */
} rsw_writer;

typedef struct {
  const uint8_t* buf;
  uint16_t len, at;
  uint8_t ok;  /* 0 once something was missing */
} rsw_reader;

static inline rsw_writer rsw_writer_on(uint8_t* buf, uint16_t cap) { rsw_writer w = {buf, cap, 0, 1}; return w; }
static inline rsw_reader rsw_reader_on(const uint8_t* buf, uint16_t len) { rsw_reader r = {buf, len, 0, 1}; return r; }

static inline void rsw_put_bytes(rsw_writer* w, const void* data, uint16_t n) {
  if (!w->ok || (uint32_t)w->len + n > w->cap) { w->ok = 0; return; }
  for (uint16_t i = 0; i < n; ++i) w->buf[w->len + i] = ((const uint8_t*)data)[i];
  w->len = (uint16_t)(w->len + n);
}
static inline void rsw_put_uint(rsw_writer* w, uint32_t v, uint8_t bytes) {
  uint8_t b[4];
  for (uint8_t i = 0; i < bytes; ++i) b[i] = (uint8_t)(v >> (8 * i));
  rsw_put_bytes(w, b, bytes);
}
static inline void rsw_put_u8(rsw_writer* w, uint8_t v) { rsw_put_uint(w, v, 1); }
static inline void rsw_put_u16(rsw_writer* w, uint16_t v) { rsw_put_uint(w, v, 2); }
static inline void rsw_put_u32(rsw_writer* w, uint32_t v) { rsw_put_uint(w, v, 4); }
static inline void rsw_put_i32(rsw_writer* w, int32_t v) { rsw_put_uint(w, (uint32_t)v, 4); }
static inline void rsw_put_f32(rsw_writer* w, float v) {
  union { float f; uint32_t u; } x;
  x.f = v;
  rsw_put_u32(w, x.u);
}
static inline void rsw_put_string(rsw_writer* w, const char* text) {
  uint16_t n = 0;
  while (text[n]) ++n;
  rsw_put_u32(w, n);
  rsw_put_bytes(w, text, n);
}

static inline uint32_t rsw_get_uint(rsw_reader* r, uint8_t bytes) {
  if (!r->ok || (uint32_t)r->at + bytes > r->len) { r->ok = 0; return 0; }
  uint32_t v = 0;
  for (uint8_t i = 0; i < bytes; ++i) v |= (uint32_t)r->buf[r->at + i] << (8 * i);
  r->at = (uint16_t)(r->at + bytes);
  return v;
}
static inline uint8_t rsw_get_u8(rsw_reader* r) { return (uint8_t)rsw_get_uint(r, 1); }
static inline uint16_t rsw_get_u16(rsw_reader* r) { return (uint16_t)rsw_get_uint(r, 2); }
static inline uint32_t rsw_get_u32(rsw_reader* r) { return rsw_get_uint(r, 4); }
static inline int32_t rsw_get_i32(rsw_reader* r) { return (int32_t)rsw_get_uint(r, 4); }
static inline float rsw_get_f32(rsw_reader* r) {
  union { float f; uint32_t u; } x;
  x.u = rsw_get_u32(r);
  return x.f;
}
/* A string into out (cap bytes with the terminating 0); a longer one fails the reader. */
static inline void rsw_get_string(rsw_reader* r, char* out, uint16_t cap) {
  const uint32_t n = rsw_get_u32(r);
  if (!r->ok || n >= cap || (uint32_t)r->at + n > r->len) { r->ok = 0; if (cap) out[0] = 0; return; }
  for (uint32_t i = 0; i < n; ++i) out[i] = (char)r->buf[r->at + i];
  out[n] = 0;
  r->at = (uint16_t)(r->at + n);
}
/* The message was read whole: nothing missing and nothing left over. */
static inline uint8_t rsw_read_whole(const rsw_reader* r) { return r->ok && r->at == r->len; }

/* ---- the message types used (md5 sums as roscpp and genmsg compute them) ------------------------------ */

#define RSW_MD5_FLOAT32 "73fcbf46b49191e672908e50842a83d4"           /* std_msgs/Float32: float32 data */
#define RSW_MD5_UINT8 "7c8164229e7d2c17eb95e9231617fdee"             /* std_msgs/UInt8: uint8 data */
#define RSW_MD5_STRING "992ce8a1687cec8c8bd883ec73ca41d1"            /* std_msgs/String: string data */
#define RSW_MD5_UINT16_MULTI_ARRAY "52f264f1c973c4b73790d384c6cb4484"
#define RSW_MD5_TIME "cd7166c74c552c311fbcc2fe5a7bc289"              /* std_msgs/Time: time data */
#define RSW_MD5_TOPIC_INFO "0ad51f88fc44892f8c10684077646005"        /* rosserial_msgs/TopicInfo */
#define RSW_MD5_LOG "11abd731c25933261cd6183bd12d6295"               /* rosserial_msgs/Log */

/* rosserial_msgs/TopicInfo: uint16 topic_id, string topic_name, string message_type, string md5sum,
 * int32 buffer_size. */
static inline void rsw_put_topic_info(rsw_writer* w, uint16_t id, const char* name, const char* type, const char* md5,
                                      int32_t buffer_size) {
  rsw_put_u16(w, id), rsw_put_string(w, name), rsw_put_string(w, type), rsw_put_string(w, md5);
  rsw_put_i32(w, buffer_size);
}

/* std_msgs/Time: uint32 secs, uint32 nsecs. */
static inline void rsw_put_time(rsw_writer* w, uint32_t sec, uint32_t nsec) { rsw_put_u32(w, sec), rsw_put_u32(w, nsec); }

/* std_msgs/UInt16MultiArray with an empty layout: uint32 dim count (0), uint32 data_offset (0), uint16[] data. */
static inline void rsw_put_u16_array(rsw_writer* w, const uint16_t* data, uint16_t n) {
  rsw_put_u32(w, 0), rsw_put_u32(w, 0), rsw_put_u32(w, n);
  for (uint16_t i = 0; i < n; ++i) rsw_put_u16(w, data[i]);
}

/* rosserial_msgs/RequestParam, on topic id 6: the device asks with "string name"; the host answers with
 * "int32[] ints, float32[] floats, string[] strings" (empty arrays when it has no such parameter). */
static inline void rsw_put_param_reply(rsw_writer* w, const int32_t* ints, uint16_t n_ints, const float* floats, uint16_t n_floats) {
  rsw_put_u32(w, n_ints);
  for (uint16_t i = 0; i < n_ints; ++i) rsw_put_i32(w, ints[i]);
  rsw_put_u32(w, n_floats);
  for (uint16_t i = 0; i < n_floats; ++i) rsw_put_f32(w, floats[i]);
  rsw_put_u32(w, 0);  /* no strings */
}

/* rosserial_msgs/Log: uint8 level (0 debug, 1 info, 2 warn, 3 error, 4 fatal), string msg. */
static inline void rsw_put_log(rsw_writer* w, uint8_t level, const char* text) { rsw_put_u8(w, level), rsw_put_string(w, text); }

#endif
