#pragma once
// A UDP socket for a SITL link (docs/sitl.md): bound to one local address and port
// (127.0.0.1 unless the scenario says otherwise), sending datagrams to the firmware and
// waiting for its replies with a wall-clock deadline, so that a silent firmware ends the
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

}  // namespace quadsim
