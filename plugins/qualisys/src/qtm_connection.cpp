// Asio with a private io_context run in short slices: each operation is started
// asynchronously and the calling thread runs the context until the operation completes, the
// deadline passes or the cancel predicate fires; then the socket is closed and the pending
// handler drained, so no handler outlives its stack frame.
#include "qtm_connection.hpp"

#include <asio.hpp>

namespace softafford::qualisys {

struct QtmConnection::Impl {
  ParseLimits limits;
  std::function<bool()> cancelled;
  asio::io_context io;
  asio::ip::tcp::socket socket{io};

  // Runs until `done`; on timeout or cancel closes the socket and throws.
  void wait(bool& done, Seconds timeout, const char* what, bool cancellable = true) {
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::nanoseconds>(timeout);
    while (!done) {
      io.restart();
      io.run_for(std::chrono::milliseconds(20));
      if (done) break;
      const bool stop = cancellable && cancelled && cancelled();
      if (stop || std::chrono::steady_clock::now() >= deadline) {
        asio::error_code ignored;
        if (stop)
          socket.cancel(ignored);
        else
          socket.close(ignored);
        io.restart();
        io.run();  // completes the aborted handler
        if (stop) throw QtmCancelled(std::string(what) + ": cancelled");
        throw QtmError(std::string(what) + ": timed out");
      }
    }
  }

  void readExactly(std::uint8_t* data, std::size_t n, Seconds timeout, const char* what) {
    bool done = false;
    asio::error_code ec;
    asio::async_read(socket, asio::buffer(data, n), [&](const asio::error_code& e, std::size_t) {
      ec = e;
      done = true;
    });
    wait(done, timeout, what);
    if (ec) throw QtmError(std::string(what) + ": " + ec.message());
  }
};

QtmConnection::QtmConnection(ParseLimits limits, std::function<bool()> cancelled)
    : impl_(std::make_unique<Impl>()) {
  impl_->limits = limits;
  impl_->cancelled = std::move(cancelled);
}

QtmConnection::~QtmConnection() {
  close();
}

void QtmConnection::connect(const std::string& host, int port, Seconds timeout) {
  Impl& m = *impl_;
  close();
  asio::error_code ec;
  asio::ip::tcp::resolver resolver(m.io);
  const auto endpoints = resolver.resolve(host, std::to_string(port), ec);
  if (ec) throw QtmError("cannot resolve " + host + ": " + ec.message());
  bool done = false;
  asio::async_connect(m.socket, endpoints,
                      [&](const asio::error_code& e, const asio::ip::tcp::endpoint&) {
                        ec = e;
                        done = true;
                      });
  const std::string what = "connecting to " + host + ":" + std::to_string(port);
  m.wait(done, timeout, what.c_str());
  if (ec) throw QtmError(what + ": " + ec.message());
  m.socket.set_option(asio::ip::tcp::no_delay(true), ec);
}

bool QtmConnection::isOpen() const {
  return impl_->socket.is_open();
}

void QtmConnection::sendCommand(const std::string& text, Seconds timeout, bool cancellable) {
  Impl& m = *impl_;
  const std::vector<std::uint8_t> packet = makeTextPacket(PacketType::Command, text);
  bool done = false;
  asio::error_code ec;
  asio::async_write(m.socket, asio::buffer(packet), [&](const asio::error_code& e, std::size_t) {
    ec = e;
    done = true;
  });
  m.wait(done, timeout, "sending a command", cancellable);
  if (ec) throw QtmError("sending '" + text + "': " + ec.message());
}

Packet QtmConnection::receive(Seconds timeout) {
  Impl& m = *impl_;
  Packet p;
  std::uint8_t header[kHeaderSize];
  m.readExactly(header, kHeaderSize, timeout, "waiting for a packet");
  if (auto error = parseHeader(header, p.header, m.limits)) {
    close();
    throw QtmError("bad packet header: " + *error);
  }
  p.bytes.resize(p.header.size);
  std::copy(header, header + kHeaderSize, p.bytes.begin());
  if (p.header.size > kHeaderSize)
    m.readExactly(p.bytes.data() + kHeaderSize, p.header.size - kHeaderSize, timeout,
                  "reading a packet body");
  return p;
}

void QtmConnection::close() noexcept {
  asio::error_code ignored;
  impl_->socket.shutdown(asio::ip::tcp::socket::shutdown_both, ignored);
  impl_->socket.close(ignored);
}

}  // namespace softafford::qualisys
