// A stand-in for ArduPilot's SITL with `--model JSON`, for CI (docs/sitl.md, "The
// stand-ins"): it speaks the firmware's side of the JSON interface
// (libraries/SITL/SIM_JSON.cpp) and flies the default airframe as ArduCopter's AltHold
// would, so that quadsim's bridge is tested on every run without the firmware.
//
// It is a test double: it shares no code with quadsim. Its servo packets are written byte
// by byte at the offsets of SIM_JSON.h's servo_packet_16; the state is read as SIM_JSON.cpp
// reads it (each key found with strstr, the numbers after it read with strtod); the
// attitude is ArduPilot's NED/FRD one, so a frame or sign mistake in the bridge flies wrong
// here too.
//
//   standin_ardupilot [--physics-port 9002] [--rc-port 5501] [--repeat-ms 1000] [--idle-exit-s 30]
//
// Lockstep as the firmware's: it sends a servo packet from a port of its own, waits for the
// state, and sends the next with frame_count one higher. Unanswered for --repeat-ms, it
// sends the same frame again. A line without every mandatory key is dropped (the frame is
// repeated, as SIM_JSON.cpp does); a timestamp that goes back starts a new flight. It exits
// after --idle-exit-s without a state, or on SIGTERM or SIGINT.
//
// The pilot, on the RC channels as ArduCopter's AltHold reads them with the parameters of
// docs/sitl.md: ch7 above 1700 us arms (RC7_OPTION 153), and the motors idle on the
// ground until the throttle stick (ch3) first asks to climb; the stick is a climb rate,
// 2.5 m/s at full (PILOT_SPEED_UP) outside 1400..1600 us (THR_DZ); roll and
// pitch sticks (ch1, ch2; high is roll right, nose up) an angle, 30 deg at full (ANGLE_MAX);
// yaw holds the heading at arming. With ch5 above 1490 us (FLTMODE4..6: Loiter) the tilt
// holds the position at take-off instead of following the sticks.

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

#include "standin_common.hpp"

namespace {

using namespace standin;

constexpr std::size_t kServoBytes = 40;  // magic, frame_rate, frame_count, pwm[16]

void put_u16(unsigned char* p, int at, unsigned v) {
  p[at] = static_cast<unsigned char>(v & 0xff);
  p[at + 1] = static_cast<unsigned char>((v >> 8) & 0xff);
}

struct Servo {
  std::uint32_t frame_count = 0;
  std::array<int, 4> pwm_us{1000, 1000, 1000, 1000};  // motors 1..4; outputs 5..16 off (0)

  void encode(unsigned char* out) const {
    std::memset(out, 0, kServoBytes);
    put_u16(out, 0, 18458);
    put_u16(out, 2, 1000);
    for (int i = 0; i < 4; ++i) out[4 + i] = static_cast<unsigned char>((frame_count >> (8 * i)) & 0xff);
    for (int i = 0; i < 4; ++i) put_u16(out, 8 + 2 * i, static_cast<unsigned>(pwm_us[static_cast<std::size_t>(i)]));
  }
};

// The numbers after "key": in the line (inside `section` when one is given), as
// SIM_JSON.cpp's parse_sensors finds them; false when the key or a number is missing.
bool read_numbers(const std::string& line, const char* section, const char* key, double* out, int count) {
  std::size_t at = 0;
  if (section[0] != '\0' && (at = line.find(std::string("\"") + section + "\"")) == std::string::npos) return false;
  const std::string quoted = std::string("\"") + key + "\":";
  if ((at = line.find(quoted, at)) == std::string::npos) return false;
  const char* p = line.c_str() + at + quoted.size();
  if (count > 1 && *p++ != '[') return false;
  for (int i = 0; i < count; ++i) {
    char* end = nullptr;
    out[i] = std::strtod(p, &end);
    if (end == p) return false;
    p = end + 1;  // past the ',' (or the ']')
  }
  return true;
}

struct State {
  double t = 0.0, gyro[3]{}, accel[3]{}, position[3]{}, velocity[3]{}, q[4]{};
};

bool parse(const std::string& line, State& s) {
  return read_numbers(line, "", "timestamp", &s.t, 1) && read_numbers(line, "imu", "gyro", s.gyro, 3) &&
         read_numbers(line, "imu", "accel_body", s.accel, 3) && read_numbers(line, "", "position", s.position, 3) &&
         read_numbers(line, "", "velocity", s.velocity, 3) && read_numbers(line, "", "quaternion", s.q, 4);
}

struct Pilot {
  int roll_us = 1500, pitch_us = 1500, throttle_us = 1000, yaw_us = 1500, mode_us = 1000, arm_us = 1000;
  bool loiter() const { return mode_us > 1490; }  // FLTMODE4..6: Loiter; FLTMODE1..3: AltHold
};

// The RC packet: 8 (or 16) little-endian uint16 channels [us].
void read_rc(const unsigned char* p, Pilot& pilot) {
  const auto channel = [p](int i) { return static_cast<int>(p[2 * i]) | (static_cast<int>(p[2 * i + 1]) << 8); };
  pilot = {channel(0), channel(1), channel(2), channel(3), channel(4), channel(6)};
}

struct Flight {
  bool started = false, armed = false, landed = true;
  double last_t = 0.0;
  double height_ref = 0.0, yaw_ref = 0.0;  // [m] up, [rad] clockwise from north
  double north_ref = 0.0, east_ref = 0.0;  // Loiter's position, set at take-off [m]
  double north_i = 0.0, east_i = 0.0;      // its integrals, against a steady wind [m s]
};

// Loiter: the tilt (roll, pitch) that holds the position at take-off, a PID on north and
// east (1.2 rad/s, the integral against the wind's drag), turned into the heading.
std::array<double, 2> loiter_tilt(const State& s, double yaw, double dt, Flight& f) {
  const double en = f.north_ref - s.position[0], ee = f.east_ref - s.position[1];
  f.north_i += en * dt, f.east_i += ee * dt;
  const double an = 1.5 * en + 0.4 * f.north_i - 1.8 * s.velocity[0];
  const double ae = 1.5 * ee + 0.4 * f.east_i - 1.8 * s.velocity[1];
  const double forward = std::cos(yaw) * an + std::sin(yaw) * ae, right = -std::sin(yaw) * an + std::cos(yaw) * ae;
  const double limit = 30 * kPi / 180;
  return {std::clamp(std::atan(right / kGravity_m_s2), -limit, limit),
          std::clamp(-std::atan(forward / kGravity_m_s2), -limit, limit)};  // nose down to go forward
}

double climb_rate(int throttle_us) {  // AltHold's: 2.5 m/s at full stick, nothing in 1400..1600 us
  if (throttle_us > 1600) return 2.5 * std::min(1.0, (throttle_us - 1600) / 400.0);
  if (throttle_us < 1400) return -2.5 * std::min(1.0, (1400 - throttle_us) / 400.0);
  return 0.0;
}

// One state in, the motors' widths out: in ArduPilot's frames, NED and forward-right-down.
void fly(const State& s, const Pilot& pilot, Flight& f, Servo& servo) {
  const double dt = f.started ? s.t - f.last_t : 0.0;
  f.started = true;
  f.last_t = s.t;
  const double w = s.q[0], x = s.q[1], y = s.q[2], z = s.q[3];
  const double roll = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  const double pitch = std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0));
  const double yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  const double height = -s.position[2], climb = -s.velocity[2];

  const bool arm = pilot.arm_us > 1700;
  if (arm && !f.armed) f.landed = true, f.yaw_ref = yaw;
  f.armed = arm;
  const double climb_ref = climb_rate(pilot.throttle_us);
  f.landed = f.landed && climb_ref <= 0.0;  // AltHold takes off when the stick asks to climb
  if (!f.armed || f.landed) {
    f.height_ref = height, f.north_ref = s.position[0], f.east_ref = s.position[1];
    f.north_i = f.east_i = 0.0;
    servo.pwm_us.fill(f.armed ? 1100 : 1000);  // MOT_SPIN_ARM once armed
    return;
  }
  f.height_ref = std::max(f.height_ref + climb_ref * dt, height - 1.0);  // no wind-up on the ground
  // Altitude: 2 rad/s at damping 0.9; the collective as a share of the four motors' full thrust.
  const double up_m_s2 = kGravity_m_s2 + 4.0 * (f.height_ref - height) + 3.6 * (climb_ref - climb);
  const double collective = kMassKg * up_m_s2 / (std::cos(roll) * std::cos(pitch)) / (4 * kThrustMaxPerMotorN);
  // Attitude: 15 rad/s at damping 0.8 on roll and pitch, a 0.1 s rate loop on yaw.
  const std::array<double, 2> tilt = pilot.loiter() ? loiter_tilt(s, yaw, dt, f)
                                                   : std::array<double, 2>{30 * kPi / 180 * stick(pilot.roll_us),
                                                                           30 * kPi / 180 * stick(pilot.pitch_us)};
  const double roll_ref = tilt[0], pitch_ref = tilt[1];
  const double to_roll = kIxxKgM2 / (2 * kArmM * kThrustMaxPerMotorN);
  const double to_yaw = kIzzKgM2 / (4 * kYawPerThrustM * kThrustMaxPerMotorN);
  const double cr = to_roll * (225 * (roll_ref - roll) - 24 * s.gyro[0]);
  const double cp = to_roll * (225 * (pitch_ref - pitch) - 24 * s.gyro[1]);
  const double cy = to_yaw * 10 * (2 * std::remainder(f.yaw_ref - yaw, 2 * kPi) - s.gyro[2]);
  // ArduCopter's "+" (AP_MotorsMatrix): 1 right CCW, 2 left CCW, 3 front CW, 4 back CW.
  // Roll right: the left motor; nose up: the front; yaw right (clockwise): the CCW motors.
  const std::array<double, 4> roll_sign{-1, 1, 0, 0}, pitch_sign{0, 0, 1, -1}, yaw_sign{1, 1, -1, -1};
  for (std::size_t i = 0; i < 4; ++i) {
    const double share = collective + roll_sign[i] * cr + pitch_sign[i] * cp + yaw_sign[i] * cy;
    // T ~ u^2 (MOT_THST_EXPO 1); no lower than MOT_SPIN_ARM's 10 % once armed.
    const double u = std::max(0.1, std::sqrt(std::clamp(share, 0.0, 1.0)));
    servo.pwm_us[i] = 1000 + static_cast<int>(std::lround(1000 * u));
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int physics_port = option(argc, argv, "--physics-port", 9002), rc_port = option(argc, argv, "--rc-port", 5501);
  const int repeat_ms = option(argc, argv, "--repeat-ms", 1000), idle_exit_s = option(argc, argv, "--idle-exit-s", 30);
  stop_on_signals();
  const int link = udp_socket("standin_ardupilot", 0), rc = udp_socket("standin_ardupilot", rc_port);
  const sockaddr_in physics = loopback(physics_port);

  Flight flight;
  Pilot pilot;
  Servo servo;
  unsigned char packet[kServoBytes], rc_packet[32 + 1];
  char line[2048];
  int idle_ms = 0;
  while (!g_stop && idle_ms < idle_exit_s * 1000) {
    servo.encode(packet);
    ::sendto(link, packet, sizeof packet, 0, reinterpret_cast<const sockaddr*>(&physics), sizeof physics);
    pollfd p{link, POLLIN, 0};
    const int ready = ::poll(&p, 1, repeat_ms);
    if (ready <= 0) {
      idle_ms += repeat_ms;
      continue;  // the same frame again
    }
    idle_ms = 0;
    const ssize_t n = ::recv(link, line, sizeof line - 1, 0);
    State state;
    if (n <= 0 || !parse(std::string(line, static_cast<std::size_t>(n)), state)) continue;  // not a state: repeat
    for (ssize_t r; (r = ::recv(rc, rc_packet, sizeof rc_packet, MSG_DONTWAIT)) > 0;) {
      if (r == 16 || r == 32) read_rc(rc_packet, pilot);
    }
    if (flight.started && state.t < flight.last_t) flight = Flight{};  // a new flight
    fly(state, pilot, flight, servo);
    ++servo.frame_count;
  }
  ::close(link);
  ::close(rc);
  return 0;
}
