// One TCP connection to a QTM RT server (Asio, standalone): framed packets in and out, every
// wait bounded by a timeout and by a cancel predicate polled every 20 ms.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "qtm_packet.hpp"

namespace softafford::qualisys {

/// A connection-level failure: refused, timed out, closed by the peer, broken framing.
class QtmError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
/// The wait was abandoned because the cancel predicate fired; the socket stays open (a
/// clean `StreamFrames Stop` can still be sent), but no further packet may be read.
class QtmCancelled : public QtmError {
 public:
  using QtmError::QtmError;
};

/// One received packet: its header and all of its bytes (header included).
struct Packet {
  PacketHeader header;
  std::vector<std::uint8_t> bytes;
  PacketType type() const { return static_cast<PacketType>(header.type); }
  std::span<const std::uint8_t> body() const {
    return std::span<const std::uint8_t>(bytes).subspan(kHeaderSize);
  }
};

class QtmConnection {
 public:
  using Seconds = std::chrono::duration<double>;
  /// `cancelled` is polled while waiting; when it returns true the wait fails at once.
  QtmConnection(ParseLimits limits, std::function<bool()> cancelled);
  ~QtmConnection();
  QtmConnection(const QtmConnection&) = delete;
  QtmConnection& operator=(const QtmConnection&) = delete;

  /// Resolves and connects (numeric or named host). Throws QtmError.
  void connect(const std::string& host, int port, Seconds timeout);
  /// Sends a Command packet (text + NUL). Throws QtmError. `cancellable`: false for the
  /// final `StreamFrames Stop` sent while stopping (bounded by `timeout` only).
  void sendCommand(const std::string& text, Seconds timeout, bool cancellable = true);
  bool isOpen() const;
  /// Receives the next packet. Throws QtmError on a timeout, a closed connection or a header
  /// that parseHeader rejects (the stream cannot be resynchronised after that).
  Packet receive(Seconds timeout);
  void close() noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace softafford::qualisys
