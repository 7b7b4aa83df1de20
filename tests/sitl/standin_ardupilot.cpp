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

bool parse(const std::string& line, NedState& s) {
  double accel[3];
  return read_numbers(line, "", "timestamp", &s.t, 1) && read_numbers(line, "imu", "gyro", s.gyro, 3) &&
         read_numbers(line, "imu", "accel_body", accel, 3) && read_numbers(line, "", "position", s.position, 3) &&
         read_numbers(line, "", "velocity", s.velocity, 3) && read_numbers(line, "", "quaternion", s.q, 4);
}

// The RC packet: 8 (or 16) little-endian uint16 channels [us]: AETR, ch5 the flight mode
// (FLTMODE4..6 above 1490 us: Loiter; FLTMODE1..3: AltHold), ch7 the arm switch.
Sticks read_rc(const unsigned char* p) {
  const auto channel = [p](int i) { return static_cast<int>(p[2 * i]) | (static_cast<int>(p[2 * i + 1]) << 8); };
  return {channel(0), channel(1), channel(2), channel(6) > 1700, channel(4) > 1490};
}

// AltHold's stick (PILOT_SPEED_UP 2.5 m/s, THR_DZ 100 us); ArduCopter's "+"
// (AP_MotorsMatrix): 1 right CCW, 2 left CCW, 3 front CW, 4 back CW: roll right lifts the
// left motor, nose up the front, yaw right the CCW ones; MOT_SPIN_ARM 10 %.
HoldPilot ardupilot_pilot() {
  return HoldPilot({2.5, 2.5, 100.0, 0.0}, {{-1, 1, 0, 0}, {0, 0, 1, -1}, {1, 1, -1, -1}}, 0.1);
}

}  // namespace

int main(int argc, char** argv) {
  const int physics_port = option(argc, argv, "--physics-port", 9002), rc_port = option(argc, argv, "--rc-port", 5501);
  const int repeat_ms = option(argc, argv, "--repeat-ms", 1000), idle_exit_s = option(argc, argv, "--idle-exit-s", 30);
  stop_on_signals();
  const int link = udp_socket("standin_ardupilot", 0), rc = udp_socket("standin_ardupilot", rc_port);
  const sockaddr_in physics = loopback(physics_port);

  HoldPilot pilot = ardupilot_pilot();
  Sticks sticks;
  Servo servo;
  double last_t = -1.0;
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
    NedState state;
    if (n <= 0 || !parse(std::string(line, static_cast<std::size_t>(n)), state)) continue;  // not a state: repeat
    for (ssize_t r; (r = ::recv(rc, rc_packet, sizeof rc_packet, MSG_DONTWAIT)) > 0;) {
      if (r == 16 || r == 32) sticks = read_rc(rc_packet);
    }
    if (state.t < last_t) pilot = ardupilot_pilot();  // a new flight
    last_t = state.t;
    const std::array<double, 4> u = pilot.fly(state, sticks);
    for (std::size_t i = 0; i < 4; ++i) servo.pwm_us[i] = 1000 + static_cast<int>(std::lround(1000 * u[i]));
    ++servo.frame_count;
  }
  ::close(link);
  ::close(rc);
  return 0;
}
