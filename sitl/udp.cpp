#include "quadsim/sitl/udp.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace quadsim {

namespace {

sockaddr_in socket_address(const Endpoint& e) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  if (e.port < 0 || e.port > 65535) throw std::runtime_error("port " + std::to_string(e.port) + " is not in [0, 65535]");
  a.sin_port = htons(static_cast<std::uint16_t>(e.port));
  if (inet_pton(AF_INET, e.address.c_str(), &a.sin_addr) != 1) {
    throw std::runtime_error("'" + e.address + "' is not an IPv4 address (dotted decimal, such as 127.0.0.1)");
  }
  return a;
}

Endpoint endpoint_of(const sockaddr_in& a) {
  std::array<char, INET_ADDRSTRLEN> text{};
  ::inet_ntop(AF_INET, &a.sin_addr, text.data(), text.size());
  return {text.data(), ntohs(a.sin_port)};
}

std::runtime_error socket_error(const std::string& what, const Endpoint& e) {
  return std::runtime_error(what + " " + to_string(e) + ": " + std::strerror(errno));
}

}  // namespace

std::string to_string(const Endpoint& e) { return e.address + ":" + std::to_string(e.port); }

UdpSocket::UdpSocket(const Endpoint& local) {
  const sockaddr_in a = socket_address(local);
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw socket_error("cannot open a UDP socket for", local);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const std::runtime_error e = socket_error("cannot bind UDP", local);
    ::close(fd_);
    throw e;
  }
}

UdpSocket::~UdpSocket() { ::close(fd_); }

void UdpSocket::send_to(const Endpoint& to, std::span<const std::uint8_t> bytes) const {
  const sockaddr_in a = socket_address(to);
  const ssize_t sent = ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&a), sizeof a);
  // ECONNREFUSED: an earlier datagram met a closed port (the firmware not up yet); the
  // link's resends and its timeout deal with that, as with a lost datagram.
  if (sent < 0 && errno != ECONNREFUSED) throw socket_error("cannot send to", to);
}

std::optional<Datagram> UdpSocket::receive(std::span<std::uint8_t> buffer, double timeout_s) const {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::max<long long>(left, 0)));
    if (ready < 0 && errno == EINTR) throw WaitInterrupted();
    if (ready <= 0) return std::nullopt;
    // MSG_TRUNC: the datagram's real length, though only buffer.size() bytes are copied.
    sockaddr_in from{};
    socklen_t from_length = sizeof from;
    const ssize_t n = ::recvfrom(fd_, buffer.data(), buffer.size(), MSG_TRUNC | MSG_DONTWAIT,
                                 reinterpret_cast<sockaddr*>(&from), &from_length);
    if (n >= 0) return Datagram{static_cast<std::size_t>(n), endpoint_of(from)};
    if (errno != EAGAIN && errno != EWOULDBLOCK && errno != ECONNREFUSED) return std::nullopt;
    if (Clock::now() >= deadline) return std::nullopt;
  }
}

}  // namespace quadsim
