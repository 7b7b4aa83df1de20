#pragma once
// What the stand-in firmwares share (docs/sitl.md, "The stand-ins"): the default airframe
// as a pilot's tune would know it, loopback sockets and the command line. Nothing of
// quadsim's: the stand-ins are the other side of each protocol, written separately.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace standin {

inline volatile std::sig_atomic_t g_stop = 0;
inline void on_signal(int) { g_stop = 1; }
inline void stop_on_signals() {
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
}

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity_m_s2 = 9.81;

// The default airframe (docs/conventions.md): each motor gives T = k (u w_max)^2 at
// throttle u, and a drag torque b / k times its thrust.
constexpr double kMassKg = 0.468;
constexpr double kThrustMaxPerMotorN = 2.980e-6 * 1000.0 * 1000.0;
constexpr double kArmM = 0.225;
constexpr double kYawPerThrustM = 1.140e-7 / 2.980e-6;  // b / k
constexpr double kIxxKgM2 = 4.856e-3, kIzzKgM2 = 8.801e-3;

inline sockaddr_in loopback(int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

// A UDP socket on 127.0.0.1:port (0: a port the kernel picks); exit 2 when it cannot bind.
inline int udp_socket(const char* program, int port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  const sockaddr_in a = loopback(port);
  if (fd < 0 || ::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    std::fprintf(stderr, "%s: cannot bind 127.0.0.1:%d: %s\n", program, port, std::strerror(errno));
    std::exit(2);
  }
  return fd;
}

inline int option(int argc, char** argv, const char* name, int fallback) {
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], name) == 0) return std::atoi(argv[i + 1]);
  }
  return fallback;
}

// [-1, 1] from a stick's microseconds, with a 50 us dead band about 1500.
inline double stick(int us) {
  const double d = (us - 1500) / 500.0;
  return d > -0.1 && d < 0.1 ? 0.0 : (d < -1.0 ? -1.0 : (d > 1.0 ? 1.0 : d));
}

}  // namespace standin
