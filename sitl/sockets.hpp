#pragma once
// The sockets of a SITL link (docs/sitl.md): UDP (Betaflight, ArduPilot) and TCP (PX4),
// bound to one local address and port (127.0.0.1 unless the scenario says otherwise),
// waiting for the firmware with a wall-clock deadline, so that a silent firmware ends the
// exchange instead of hanging the run.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

namespace quadsim {

// An IPv4 address and port, as the scenario writes them.
struct Endpoint {
  std::string address = "127.0.0.1";
  std::int64_t port = 0;
};
std::string to_string(const Endpoint& e);  // "127.0.0.1:9003"

// One datagram received: its full length (it may be longer than the buffer it was read
// into) and where it came from.
struct Datagram {
  std::size_t length = 0;
  Endpoint from;
};

struct WaitInterrupted : std::runtime_error {
  WaitInterrupted() : std::runtime_error("interrupted by a signal") {}
};

class UdpSocket {
 public:
  // Binds to `local`; throws std::runtime_error naming it (an address that is not IPv4
  // dotted decimal, a port in use).
  explicit UdpSocket(const Endpoint& local);
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  ~UdpSocket();

  // Sends one datagram; throws std::runtime_error when the kernel refuses it.
  void send_to(const Endpoint& to, std::span<const std::uint8_t> bytes) const;
  // The next datagram, its first buffer.size() bytes copied into buffer (a longer one is cut
  // there but its full length returned, so the caller sees it was oversized); nullopt when
  // none arrives within timeout_s of wall time (0: only one already queued).
  // Throws WaitInterrupted when a signal arrives while it waits (SIGINT, SIGTERM: the run
  // is being stopped; the wait is not resumed).
  std::optional<Datagram> receive(std::span<std::uint8_t> buffer, double timeout_s) const;

 private:
  int fd_ = -1;
};

// One TCP connection, with TCP_NODELAY (each message goes out at once).
class TcpStream {
 public:
  explicit TcpStream(int fd);
  // A connection to `to`, tried again until timeout_s of wall time (the listener may not be
  // up yet); nullopt when none is made. For a firmware's side of a link (tests, benchmarks).
  static std::optional<TcpStream> connect(const Endpoint& to, double timeout_s);
  TcpStream(TcpStream&& other) noexcept;
  TcpStream& operator=(TcpStream&& other) noexcept;
  TcpStream(const TcpStream&) = delete;
  ~TcpStream();

  // Sends all of `bytes`; false when the peer has closed the connection.
  bool send(std::span<const std::uint8_t> bytes) const;
  // The bytes that arrive within timeout_s of wall time, copied into buffer: their count,
  // 0 when the peer has closed the connection, nullopt when none arrive in time. Throws
  // WaitInterrupted as UdpSocket::receive does.
  std::optional<std::size_t> receive(std::span<std::uint8_t> buffer, double timeout_s) const;

 private:
  int fd_ = -1;
};

// A listening TCP socket: the firmware connects to it (PX4's simulator_mavlink).
class TcpListener {
 public:
  // Binds to `local` and listens; throws std::runtime_error naming it.
  explicit TcpListener(const Endpoint& local);
  TcpListener(const TcpListener&) = delete;
  ~TcpListener();
  // The first connection within timeout_s of wall time; nullopt when none.
  std::optional<TcpStream> accept(double timeout_s) const;

 private:
  int fd_ = -1;
};

}  // namespace quadsim
