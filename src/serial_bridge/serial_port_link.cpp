#include "fleet_mapping/serial_bridge/serial_port_link.h"

#include <boost/asio.hpp>

#include <array>
#include <chrono>
#include <future>
#include <thread>
#include <vector>

namespace fleet_mapping {
namespace serial_bridge {
namespace asio = boost::asio;

struct SerialPortLink::Impl {
  Impl(SerialPortLink* s, std::string d, unsigned b, double r, Callbacks c)
      : self(s), device(std::move(d)), baud(b), retry_s(r), cb(std::move(c)) {}
  SerialPortLink* self;
  std::string device;
  unsigned baud;
  double retry_s;
  Callbacks cb;
  asio::io_context io;
  asio::serial_port port{io};
  asio::steady_timer retry{io}, quiet{io};
  std::array<uint8_t, 512> buf{};
  std::thread thread;
  bool ever_opened = false, stopping = false;
  asio::executor_work_guard<asio::io_context::executor_type> work{io.get_executor()};

  void tryOpen() {
    boost::system::error_code ec;
    port.open(device, ec);
    if (!ec) {
      using sp = asio::serial_port_base;
      port.set_option(sp::baud_rate(baud), ec);
      port.set_option(sp::character_size(8), ec), port.set_option(sp::parity(sp::parity::none), ec);
      port.set_option(sp::stop_bits(sp::stop_bits::one), ec), port.set_option(sp::flow_control(sp::flow_control::none), ec);
      ec.clear();  // a pty takes no baud rate; that is fine
    }
    if (ec || !port.is_open()) {
      ++self->open_failures_;
      if (port.is_open()) port.close(ec);
      return scheduleRetry();
    }
    if (ever_opened) ++self->reconnects_;
    ever_opened = true, self->open_ = true;
    if (cb.opened) cb.opened();
    read();
  }

  // Last on the port's thread, after every write queued before it (the host's goodbye): nothing pending is left.
  void shutdown() {
    stopping = true;
    boost::system::error_code ec;
    retry.cancel(), quiet.cancel();
    port.close(ec);
  }

  void scheduleRetry() {
    if (stopping) return;
    retry.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(retry_s)));
    retry.async_wait([this](const boost::system::error_code& e) {
      if (!e) tryOpen();
    });
  }

  void fail(const std::string& why) {  // once per opening: the aborted read after a close comes here too
    if (!self->open_.load()) return;
    boost::system::error_code ec;
    port.close(ec);
    self->open_ = false;
    if (cb.closed) cb.closed(why);
    scheduleRetry();
  }

  void read() {
    port.async_read_some(asio::buffer(buf), [this](const boost::system::error_code& e, size_t n) {
      if (e == asio::error::operation_aborted) return;
      if (e) return fail(e.message());
      if (n == 0) return fail("end of file");
      if (cb.bytes) cb.bytes(buf.data(), n);
      quiet.expires_after(std::chrono::milliseconds(2));
      quiet.async_wait([this](const boost::system::error_code& q) {
        if (!q && cb.quiet) cb.quiet();
      });
      read();
    });
  }
};

SerialPortLink::SerialPortLink(std::string device, unsigned baud, double retry_s, Callbacks cb)
    : impl_(new Impl(this, std::move(device), baud, retry_s, std::move(cb))) {}

// The queued writes go out first (a TX stop said on the way out reaches the device); a port that does not drain
// within a second is abandoned.
SerialPortLink::~SerialPortLink() {
  impl_->work.reset();
  if (impl_->thread.joinable()) {
    auto done = std::make_shared<std::promise<void>>();
    std::future<void> finished = done->get_future();
    asio::post(impl_->io, [this, done] { impl_->shutdown(), done->set_value(); });
    if (finished.wait_for(std::chrono::seconds(1)) != std::future_status::ready) impl_->io.stop();
    impl_->thread.join();
  }
}

void SerialPortLink::start() {
  asio::post(impl_->io, [this] { impl_->tryOpen(); });
  impl_->thread = std::thread([this] { impl_->io.run(); });
}

bool SerialPortLink::write(const uint8_t* data, size_t n) {
  if (!open_.load()) return false;
  auto bytes = std::make_shared<std::vector<uint8_t>>(data, data + n);
  asio::post(impl_->io, [this, bytes] {
    if (!impl_->port.is_open()) return;
    boost::system::error_code ec;
    asio::write(impl_->port, asio::buffer(*bytes), ec);
    if (ec) impl_->fail(ec.message());
  });
  return true;
}

}  // namespace serial_bridge
}  // namespace fleet_mapping
