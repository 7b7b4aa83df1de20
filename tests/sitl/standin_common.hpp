#pragma once
// What the stand-in firmwares share (docs/sitl.md, "The stand-ins"): the default airframe
// as a pilot's tune would know it, loopback sockets and the command line. Nothing of
// quadsim's: the stand-ins are the other side of each protocol, written separately.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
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

// What a firmware knows of the vehicle, in north-east-down and forward-right-down.
struct NedState {
  double t = 0.0;                      // [s]
  double gyro[3]{};                    // body rates [rad/s]
  double position[3]{}, velocity[3]{};  // [m], [m/s]
  double q[4]{1, 0, 0, 0};             // forward-right-down to north-east-down, w x y z
};

struct Sticks {
  int roll_us = 1500, pitch_us = 1500, throttle_us = 1000;
  bool armed = false, hold_position = false;  // the arm switch; a position-holding mode
};

// The throttle stick as a climb rate: full up and down speeds [m/s], nothing inside the
// dead band about 1500 us [us either side], and an expo e on the deflection x outside it,
// (1 - e) x + e x^3 (PX4's MPC_Z_MAN_EXPO; 0: linear, as ArduCopter's).
struct ClimbStick {
  double up_m_s = 2.5, down_m_s = 2.5, dead_band_us = 100.0, expo = 0.0;
  double rate(int throttle_us) const {
    const double d = throttle_us - 1500.0, span = 500.0 - dead_band_us;
    const double x = std::min(1.0, (std::abs(d) - dead_band_us) / span);
    if (x <= 0.0) return 0.0;
    const double shaped = (1.0 - expo) * x + expo * x * x * x;
    return d > 0.0 ? up_m_s * shaped : -down_m_s * shaped;
  }
};

// Which way each of four motors pushes roll right, nose up and yaw right (clockwise), on a
// "+" airframe with arm kArmM: +1, -1 or 0.
struct PlusMixer {
  std::array<double, 4> roll, pitch, yaw;
};

// Height hold with the stick as a climb rate (ArduCopter's AltHold, PX4's Altitude mode),
// and optionally position hold (Loiter, Position): each motor's command u in [0, 1]
// (T ~ u^2), 0 disarmed, `idle` armed on the ground until the stick first asks to climb.
class HoldPilot {
 public:
  HoldPilot(ClimbStick climb, PlusMixer mixer, double idle) : climb_(climb), mixer_(mixer), idle_(idle) {}

  std::array<double, 4> fly(const NedState& s, const Sticks& sticks) {
    const double dt = started_ ? s.t - last_t_ : 0.0;
    started_ = true, last_t_ = s.t;
    const double w = s.q[0], x = s.q[1], y = s.q[2], z = s.q[3];
    const double roll = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
    const double pitch = std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0));
    const double yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
    const double height = -s.position[2], climb = -s.velocity[2];
    if (sticks.armed && !armed_) landed_ = true, yaw_ref_ = yaw;
    armed_ = sticks.armed;
    const double climb_ref = climb_.rate(sticks.throttle_us);
    landed_ = landed_ && climb_ref <= 0.0;
    if (!armed_ || landed_) {
      height_ref_ = height, north_ref_ = s.position[0], east_ref_ = s.position[1];
      north_i_ = east_i_ = 0.0;
      const double u = armed_ ? idle_ : 0.0;
      return {u, u, u, u};
    }
    height_ref_ = std::max(height_ref_ + climb_ref * dt, height - 1.0);  // no wind-up on the ground
    // Height: 2 rad/s at damping 0.9; the collective as a share of the motors' full thrust.
    const double up_m_s2 = kGravity_m_s2 + 4.0 * (height_ref_ - height) + 3.6 * (climb_ref - climb);
    const double collective = kMassKg * up_m_s2 / (std::cos(roll) * std::cos(pitch)) / (4 * kThrustMaxPerMotorN);
    const std::array<double, 2> tilt = sticks.hold_position ? hold_tilt(s, yaw, dt)
                                                            : std::array<double, 2>{30 * kPi / 180 * stick(sticks.roll_us),
                                                                                    30 * kPi / 180 * stick(sticks.pitch_us)};
    // Attitude: 15 rad/s at damping 0.8 on roll and pitch, a 0.1 s rate loop on yaw.
    const double to_roll = kIxxKgM2 / (2 * kArmM * kThrustMaxPerMotorN);
    const double to_yaw = kIzzKgM2 / (4 * kYawPerThrustM * kThrustMaxPerMotorN);
    const double cr = to_roll * (225 * (tilt[0] - roll) - 24 * s.gyro[0]);
    const double cp = to_roll * (225 * (tilt[1] - pitch) - 24 * s.gyro[1]);
    const double cy = to_yaw * 10 * (2 * std::remainder(yaw_ref_ - yaw, 2 * kPi) - s.gyro[2]);
    std::array<double, 4> u{};
    for (std::size_t i = 0; i < 4; ++i) {
      const double share = collective + mixer_.roll[i] * cr + mixer_.pitch[i] * cp + mixer_.yaw[i] * cy;
      u[i] = std::max(idle_, std::sqrt(std::clamp(share, 0.0, 1.0)));
    }
    return u;
  }

 private:
  // The tilt (roll, pitch) that holds the position at take-off: a PID on north and east
  // (1.2 rad/s, the integral against a wind's drag), turned into the heading.
  std::array<double, 2> hold_tilt(const NedState& s, double yaw, double dt) {
    const double en = north_ref_ - s.position[0], ee = east_ref_ - s.position[1];
    north_i_ += en * dt, east_i_ += ee * dt;
    const double an = 1.5 * en + 0.4 * north_i_ - 1.8 * s.velocity[0];
    const double ae = 1.5 * ee + 0.4 * east_i_ - 1.8 * s.velocity[1];
    const double forward = std::cos(yaw) * an + std::sin(yaw) * ae, right = -std::sin(yaw) * an + std::cos(yaw) * ae;
    const double limit = 30 * kPi / 180;
    return {std::clamp(std::atan(right / kGravity_m_s2), -limit, limit),
            std::clamp(-std::atan(forward / kGravity_m_s2), -limit, limit)};  // nose down to go forward
  }

  ClimbStick climb_;
  PlusMixer mixer_;
  double idle_;
  bool started_ = false, armed_ = false, landed_ = true;
  double last_t_ = 0.0, height_ref_ = 0.0, yaw_ref_ = 0.0;  // [s], [m] up, [rad] clockwise from north
  double north_ref_ = 0.0, east_ref_ = 0.0, north_i_ = 0.0, east_i_ = 0.0;
};

}  // namespace standin
