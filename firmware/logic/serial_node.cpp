#include "serial_node.h"

namespace firmware {

const char* resetCauseName(uint8_t mcusr) {  // bits: PORF 0, EXTRF 1, BORF 2, WDRF 3, JTRF 4
  if (mcusr & 0x08) return "watchdog";
  if (mcusr & 0x04) return "brown-out";
  if (mcusr & 0x02) return "external";
  if (mcusr & 0x01) return "power-on";
  if (mcusr & 0x10) return "jtag";
  return "unknown";
}

const TopicDef SerialNode::kSubscribers[kSubscriberCount] = {
    {kLeftSpeed, "robot/motor/left/speed", "std_msgs/Float32", RSW_MD5_FLOAT32},
    {kRightSpeed, "robot/motor/right/speed", "std_msgs/Float32", RSW_MD5_FLOAT32},
    {kMotorCap, "robot/motor/cap", "std_msgs/Float32", RSW_MD5_FLOAT32},
    {kModeCommand, "robot/mode", "std_msgs/UInt8", RSW_MD5_UINT8},
    {kLedRed, "robot/led/red", "std_msgs/UInt8", RSW_MD5_UINT8},
    {kLedGreen, "robot/led/green", "std_msgs/UInt8", RSW_MD5_UINT8},
    {kLedBlue, "robot/led/blue", "std_msgs/UInt8", RSW_MD5_UINT8},
    {kPing, "robot/ping", "std_msgs/UInt8", RSW_MD5_UINT8},
#ifdef FIRMWARE_TEST_HOOKS
    {kHang, "robot/debug/hang", "std_msgs/UInt8", RSW_MD5_UINT8},
#endif
};

const TopicDef SerialNode::kPublishers[kPublisherCount] = {
    {kCurrentLeft, "robot/current/left", "std_msgs/Float32", RSW_MD5_FLOAT32},
    {kCurrentRight, "robot/current/right", "std_msgs/Float32", RSW_MD5_FLOAT32},
    {kRcTopic, "robot/rc", "std_msgs/UInt16MultiArray", RSW_MD5_UINT16_MULTI_ARRAY},
    {kModeState, "robot/mode/state", "std_msgs/UInt8", RSW_MD5_UINT8},
    {kStatus, "robot/status", "std_msgs/String", RSW_MD5_STRING},
    {kPong, "robot/pong", "std_msgs/UInt8", RSW_MD5_UINT8},
    {kResetCause, "robot/reset_cause", "std_msgs/String", RSW_MD5_STRING}};

const char* const SerialNode::kParameters[3] = {"speed_timeout_ms", "over_current_amps", "rc_timeout_ms"};

SerialNode::SerialNode(RobotLogic& logic, Link& link) : logic_(logic), link_(link) {
  rsw_parser_init(&parser_, rx_, kRxBytes, &SerialNode::frameThunk, this);
}

void SerialNode::frameThunk(void* self, uint16_t topic, const uint8_t* payload, uint16_t len) {
  static_cast<SerialNode*>(self)->onFrame(topic, payload, len);
}

void SerialNode::onByte(uint8_t b, uint32_t now_ms) {
  now_ms_ = now_ms;
  rsw_feed(&parser_, b);
}

void SerialNode::onQuiet() { rsw_parser_flush(&parser_); }

void SerialNode::send(uint16_t topic, const rsw_writer& w) {
  if (!w.ok) return;
  const uint16_t n = rsw_encode(tx_, kTxBytes, topic, w.buf, w.len);
  if (n) link_.write(tx_, n);
}

void SerialNode::sendFloat(uint16_t topic, float v) {
  rsw_writer w = rsw_writer_on(payload_, kTxBytes);
  rsw_put_f32(&w, v);
  send(topic, w);
}

void SerialNode::sendU8(uint16_t topic, uint8_t v) {
  rsw_writer w = rsw_writer_on(payload_, kTxBytes);
  rsw_put_u8(&w, v);
  send(topic, w);
}

// Publishers on id 0, subscribers on id 1, each with the largest payload it takes (rosserial's buffer_size: the
// message, not the frame; our buffers hold whole frames).
void SerialNode::sendTopics() {
  for (const TopicDef& t : kPublishers) {
    rsw_writer w = rsw_writer_on(payload_, kTxBytes);
    rsw_put_topic_info(&w, t.id, t.name, t.type, t.md5, kTxBytes - RSW_OVERHEAD);
    send(RSW_ID_PUBLISHER, w);
  }
  for (const TopicDef& t : kSubscribers) {
    rsw_writer w = rsw_writer_on(payload_, kTxBytes);
    rsw_put_topic_info(&w, t.id, t.name, t.type, t.md5, kRxBytes - RSW_OVERHEAD);
    send(RSW_ID_SUBSCRIBER, w);
  }
}

void SerialNode::requestTime(uint32_t now_ms) {
  rsw_writer w = rsw_writer_on(payload_, kTxBytes);
  rsw_put_time(&w, 0, 0);
  send(RSW_ID_TIME, w);
  last_time_request_ms_ = now_ms, time_asked_ = true;
}

// One parameter at a time; a host that does not answer within a second is not asked again for that one.
void SerialNode::requestParameter(uint32_t now_ms) {
  if (param_waiting_ && now_ms - param_asked_ms_ < 1000) return;
  if (param_waiting_) ++param_next_, param_waiting_ = false;
  if (param_next_ >= sizeof kParameters / sizeof kParameters[0]) return;
  rsw_writer w = rsw_writer_on(payload_, kTxBytes);
  rsw_put_string(&w, kParameters[param_next_]);
  param_waiting_ = true, param_asked_ms_ = now_ms;  // before sending: the answer may come at once
  send(RSW_ID_PARAMETER_REQUEST, w);
}

// The host's answer: the first int, else the first float, sets the parameter; empty arrays keep the default.
void SerialNode::onParameter(const uint8_t* payload, uint16_t len) {
  if (!param_waiting_) return;
  rsw_reader r = rsw_reader_on(payload, len);
  const uint32_t n_ints = rsw_get_u32(&r);
  const int32_t first_int = n_ints ? rsw_get_i32(&r) : 0;
  for (uint32_t i = 1; i < n_ints && r.ok; ++i) rsw_get_i32(&r);
  const uint32_t n_floats = rsw_get_u32(&r);
  const float first_float = n_floats ? rsw_get_f32(&r) : 0.0f;
  if (r.ok && (n_ints || n_floats)) logic_.setParameter(kParameters[param_next_], n_ints ? static_cast<float>(first_int) : first_float);
  param_waiting_ = false, ++param_next_;
}

void SerialNode::onFrame(uint16_t topic, const uint8_t* payload, uint16_t len) {
  last_host_ms_ = now_ms_;
  rsw_reader r = rsw_reader_on(payload, len);
  if (topic == RSW_ID_PUBLISHER && len == 0) {  // a (new) host: topics, time, and its parameters again
    param_next_ = 0, param_waiting_ = false;
    return sendTopics(), requestTime(now_ms_);
  }
  if (topic == RSW_ID_TIME) return (void)(synced_ = true);
  if (topic == RSW_ID_TX_STOP) return (void)(synced_ = false);
  if (topic == RSW_ID_PARAMETER_REQUEST) return onParameter(payload, len);
  if (topic == kLeftSpeed || topic == kRightSpeed || topic == kMotorCap) {
    const float v = rsw_get_f32(&r);
    if (!rsw_read_whole(&r)) return;  // a payload of the wrong size: not this type
    if (topic == kMotorCap) logic_.onCap(v);
    else logic_.onSpeed(topic == kLeftSpeed ? kLeft : kRight, v, now_ms_);
    return;
  }
#ifdef FIRMWARE_TEST_HOOKS
  if (topic == kHang) return (void)(hang_requested_ = true);
#endif
  if (topic >= kModeCommand && topic <= kPing) {
    const uint8_t v = rsw_get_u8(&r);
    if (!rsw_read_whole(&r)) return;
    if (topic == kPing) {
      return sendU8(kPong, v);
    }
    if (topic == kModeCommand) logic_.onMode(v);
    else logic_.onLed(static_cast<uint8_t>(topic - kLedRed), v);
  }
}

void SerialNode::publish(const Inputs& in, const Outputs& out, uint32_t now_ms) {
  if (!time_asked_ || now_ms - last_time_request_ms_ >= kTimeRequestMs) requestTime(now_ms);
  if (!synced_) return;  // nobody listens before the topics are negotiated
  requestParameter(now_ms);
  if (now_ms - last_current_ms_ >= 50) {  // 20 Hz
    sendFloat(kCurrentLeft, in.current_amps[kLeft]), sendFloat(kCurrentRight, in.current_amps[kRight]);
    last_current_ms_ = now_ms;
  }
  if (now_ms - last_rc_ms_ >= 100) {  // 10 Hz
    rsw_writer w = rsw_writer_on(payload_, kTxBytes);
    rsw_put_u16_array(&w, in.rc_us, kRcChannels);
    send(kRcTopic, w);
    last_rc_ms_ = now_ms;
  }
  if (now_ms - last_mode_ms_ >= 500) {  // 2 Hz
    sendU8(kModeState, static_cast<uint8_t>(out.mode | (out.headless ? 0x80 : 0)));
    last_mode_ms_ = now_ms;
  }
  if (now_ms - last_reset_ms_ >= 1000) {  // 1 Hz
    rsw_writer w = rsw_writer_on(payload_, kTxBytes);
    rsw_put_string(&w, reset_cause_);
    send(kResetCause, w);
    last_reset_ms_ = now_ms;
  }
  if (out.status != last_status_ || now_ms - last_status_ms_ >= 1000) {  // on change, else 1 Hz
    rsw_writer w = rsw_writer_on(payload_, kTxBytes);
    rsw_put_string(&w, out.status);
    send(kStatus, w);
    last_status_ = out.status, last_status_ms_ = now_ms;
  }
}

}  // namespace firmware
