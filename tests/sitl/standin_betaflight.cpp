// A stand-in for betaflight_SITL, for CI (docs/sitl.md, "The stand-in"): it speaks the
// firmware's side of Betaflight's SITL protocol (src/platform/SIMULATOR/sitl.c) and flies
// the default airframe the way Betaflight's angle mode with altitude hold would, so that
// quadsim's bridge is tested on every run without the firmware.
//
// It is a test double: it shares no code with quadsim. Its packets are read and written
// byte by byte here, at the offsets of Betaflight's structs, and it recovers the attitude
// as sitl.c does, so a frame or byte-order mistake in the bridge flies wrong here too.
//
//   standin_betaflight [--state-port 9003] [--rc-port 9004] [--motor-port 9002] [--idle-exit-s 30]
//
// Lockstep as the firmware's: one servo_packet for each fdm_packet. A packet whose
// timestamp repeats the last one's (a resend) gets the last answer again; one that goes
// back in time starts a new flight. It exits after --idle-exit-s without a packet, or on
// SIGTERM or SIGINT.
//
// The pilot, on the RC channels (AETR, AUX1..), as Betaflight's angle mode reads them:
// AUX1 (ch5) above 1700 us arms; the throttle stick (ch3) is the motors' base throttle,
// (ch3 - 1000) / 1000, no lower than Betaflight's 5.5 % idle; roll and pitch sticks an
// angle, 30 deg at full (+-50 us dead band); yaw holds the heading at arming.

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "standin_common.hpp"

namespace {

using namespace standin;

// Betaflight's quad-X: the arm from the centre to each motor, along F's axes.
constexpr double kArmXm = kArmM / 1.4142135623730951;

double double_at(const unsigned char* p, int index) {
  // Little-endian IEEE 754, assembled from bytes (not a struct cast).
  std::uint64_t bits = 0;
  for (int i = 7; i >= 0; --i) bits = (bits << 8) | p[8 * index + i];
  double d;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}

void put_float(unsigned char* p, int index, float f) {
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  for (int i = 0; i < 4; ++i) p[4 * index + i] = static_cast<unsigned char>(bits >> (8 * i));
}

struct Pilot {
  int roll_us = 1500, pitch_us = 1500, throttle_us = 1000, yaw_us = 1500, aux1_us = 1000;
};

// The RC packet: a double timestamp, then 16 little-endian uint16 channels.
void read_rc(const unsigned char* p, Pilot& pilot) {
  const auto channel = [p](int i) { return static_cast<int>(p[8 + 2 * i]) | (static_cast<int>(p[9 + 2 * i]) << 8); };
  pilot = {channel(0), channel(1), channel(2), channel(3), channel(4)};
}

struct Flight {
  bool started = false, armed = false;
  double last_t = 0.0;
  double yaw_ref = 0.0;  // the heading at arming [rad]
  std::array<float, 4> motors{};
};

// One fdm_packet in, the motors out.
void fly(const unsigned char* fdm, const Pilot& pilot, Flight& f) {
  f.started = true;
  f.last_t = double_at(fdm, 0);
  // Body rates in the FC's forward-left-up frame: the packet has pitch nose-up positive.
  const double p = double_at(fdm, 1), q = -double_at(fdm, 2), r = double_at(fdm, 3);
  // sitl.c: q_NWU = Rz(pi/2) Rx(pi) q_pkt Rx(pi).
  const double pw = double_at(fdm, 7), px = double_at(fdm, 8), py = -double_at(fdm, 9), pz = -double_at(fdm, 10);
  const double k = 0.70710678118654752;
  const double w = k * (pw - pz), x = k * (px - py), y = k * (py + px), z = k * (pz + pw);
  const double roll = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  const double pitch = std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0));  // nose down positive (FLU)
  const double yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));

  const bool arm = pilot.aux1_us > 1700;
  if (arm && !f.armed) f.yaw_ref = yaw;
  f.armed = arm;
  if (!f.armed) {
    f.motors = {0, 0, 0, 0};
    return;
  }
  const double throttle = std::max(0.055, (pilot.throttle_us - 1000) / 1000.0);
  const double collective = throttle * throttle;  // the share of full thrust: T ~ u^2
  // Attitude: 15 rad/s at damping 0.8 on roll and pitch, a 0.1 s rate loop on yaw. Pitch
  // stick forward (above 1500) is nose down, positive about y in forward-left-up.
  const double roll_ref = 30 * kPi / 180 * stick(pilot.roll_us), pitch_ref = 30 * kPi / 180 * stick(pilot.pitch_us);
  const double to_roll = kIxxKgM2 / (4 * kArmXm * kThrustMaxPerMotorN);
  const double to_yaw = kIzzKgM2 / (4 * kYawPerThrustM * kThrustMaxPerMotorN);
  const double cr = to_roll * (225 * (roll_ref - roll) - 24 * p);
  const double cp = to_roll * (225 * (pitch_ref - pitch) - 24 * q);
  const double yaw_error = std::remainder(f.yaw_ref - yaw, 2 * kPi);
  const double cy = to_yaw * 10 * (2 * yaw_error - r);
  // Betaflight's quad-X in the FC's frame: 1 rear right CW, 2 front right CCW, 3 rear left
  // CCW, 4 front left CW. Roll right: the left motors; nose down: the rear; yaw left
  // (CCW body): the CW motors.
  const std::array<double, 4> roll_sign{-1, -1, 1, 1}, pitch_sign{1, -1, 1, -1}, yaw_sign{1, -1, -1, 1};
  for (int i = 0; i < 4; ++i) {
    const double share = collective + roll_sign[i] * cr + pitch_sign[i] * cp + yaw_sign[i] * cy;
    f.motors[i] = static_cast<float>(std::sqrt(std::clamp(share, 0.0, 1.0)));
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int state_port = option(argc, argv, "--state-port", 9003), rc_port = option(argc, argv, "--rc-port", 9004);
  const int motor_port = option(argc, argv, "--motor-port", 9002), idle_exit_s = option(argc, argv, "--idle-exit-s", 30);
  stop_on_signals();
  const int state = udp_socket("standin_betaflight", state_port), rc = udp_socket("standin_betaflight", rc_port);
  const sockaddr_in to = loopback(motor_port);

  Flight flight;
  Pilot pilot;
  unsigned char fdm[144 + 1], rc_packet[40 + 1], servo[16];
  while (!g_stop) {
    pollfd p{state, POLLIN, 0};
    const int ready = ::poll(&p, 1, idle_exit_s * 1000);
    if (ready == 0) break;  // nobody is flying
    if (ready < 0) continue;
    if (::recv(state, fdm, sizeof fdm, 0) != 144) continue;  // the firmware ignores other sizes
    // RC is sent before the state; loopback has delivered it already.
    while (::recv(rc, rc_packet, sizeof rc_packet, MSG_DONTWAIT) == 40) read_rc(rc_packet, pilot);
    const double t = double_at(fdm, 0);
    if (flight.started && t < flight.last_t) flight = Flight{};  // a new flight
    if (!flight.started || t > flight.last_t) fly(fdm, pilot, flight);
    for (int i = 0; i < 4; ++i) put_float(servo, i, flight.motors[static_cast<std::size_t>(i)]);
    ::sendto(state, servo, sizeof servo, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  }
  ::close(state);
  ::close(rc);
  return 0;
}
