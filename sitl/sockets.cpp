#include "quadsim/sitl/sockets.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <utility>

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

using Clock = std::chrono::steady_clock;

Clock::time_point deadline_after(double timeout_s) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
}

// Whether fd has something to read before the deadline (0: only if it has now). Throws
// WaitInterrupted when a signal arrives while it waits.
bool readable(int fd, Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  pollfd p{fd, POLLIN, 0};
  const int ready = ::poll(&p, 1, static_cast<int>(std::max<long long>(left, 0)));
  if (ready < 0 && errno == EINTR) throw WaitInterrupted();
  return ready > 0;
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
  const Clock::time_point deadline = deadline_after(timeout_s);
  while (readable(fd_, deadline)) {
    // MSG_TRUNC: the datagram's real length, though only buffer.size() bytes are copied.
    sockaddr_in from{};
    socklen_t from_length = sizeof from;
    const ssize_t n = ::recvfrom(fd_, buffer.data(), buffer.size(), MSG_TRUNC | MSG_DONTWAIT,
                                 reinterpret_cast<sockaddr*>(&from), &from_length);
    if (n >= 0) return Datagram{static_cast<std::size_t>(n), endpoint_of(from)};
    if (errno != EAGAIN && errno != EWOULDBLOCK && errno != ECONNREFUSED) return std::nullopt;
  }
  return std::nullopt;
}

TcpStream::TcpStream(int fd) : fd_(fd) {
  const int yes = 1;
  ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
}

std::optional<TcpStream> TcpStream::connect(const Endpoint& to, double timeout_s) {
  const sockaddr_in a = socket_address(to);
  const Clock::time_point deadline = deadline_after(timeout_s);
  do {
    const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd >= 0 && ::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0) return TcpStream(fd);
    if (fd >= 0) ::close(fd);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  } while (Clock::now() < deadline);
  return std::nullopt;
}

TcpStream::TcpStream(TcpStream&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

TcpStream& TcpStream::operator=(TcpStream&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

TcpStream::~TcpStream() {
  if (fd_ >= 0) ::close(fd_);
}

bool TcpStream::send(std::span<const std::uint8_t> bytes) const {
  while (!bytes.empty()) {
    const ssize_t n = ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);  // no SIGPIPE: a closed peer is an answer
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes = bytes.subspan(static_cast<std::size_t>(n));
  }
  return true;
}

std::optional<std::size_t> TcpStream::receive(std::span<std::uint8_t> buffer, double timeout_s) const {
  const Clock::time_point deadline = deadline_after(timeout_s);
  while (readable(fd_, deadline)) {
    const ssize_t n = ::recv(fd_, buffer.data(), buffer.size(), MSG_DONTWAIT);
    if (n >= 0) return static_cast<std::size_t>(n);
    if (errno != EAGAIN && errno != EWOULDBLOCK) return 0;  // reset: as good as closed
  }
  return std::nullopt;
}

TcpListener::TcpListener(const Endpoint& local) {
  const sockaddr_in a = socket_address(local);
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw socket_error("cannot open a TCP socket for", local);
  const int yes = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);  // a port left in TIME_WAIT by the last run
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0 || ::listen(fd_, 1) != 0) {
    const std::runtime_error e = socket_error("cannot listen on TCP", local);
    ::close(fd_);
    throw e;
  }
}

TcpListener::~TcpListener() { ::close(fd_); }

std::optional<TcpStream> TcpListener::accept(double timeout_s) const {
  const Clock::time_point deadline = deadline_after(timeout_s);
  while (readable(fd_, deadline)) {
    const int fd = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd >= 0) return TcpStream(fd);
  }
  return std::nullopt;
}

}  // namespace quadsim
