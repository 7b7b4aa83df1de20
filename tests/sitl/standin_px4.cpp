// A stand-in for PX4's SITL with simulator_mavlink, for CI (docs/sitl.md, "The stand-ins"):
// it connects to the simulator's TCP port as PX4 does, reads MAVLink 2 frames, and answers
// each HIL_SENSOR with the HIL_ACTUATOR_CONTROLS of PX4's Altitude mode, so that quadsim's
// bridge is tested on every run without the firmware.
//
// It is a test double: it shares no code with quadsim. Its frames are read and written
// byte by byte here, with its own X.25 CRC and each message's CRC_EXTRA from common.xml;
// the attitude and position come from HIL_STATE_QUATERNION (the truth, in PX4's NED and
// forward-right-down), the rates from HIL_SENSOR, so a frame or sign mistake in the bridge
// flies wrong here too.
//
//   standin_px4 [--port 4560] [--idle-exit-s 30]
//
// Lockstep as PX4's: one HIL_ACTUATOR_CONTROLS per HIL_SENSOR, stamped with its time_usec,
// computed from the last truth before it. When quadsim closes the connection it connects
// again for the next run (a real PX4 connects once). It exits after --idle-exit-s without
// a connection, or on SIGTERM or SIGINT.
//
// The pilot, on RC_CHANNELS as PX4's Altitude mode reads them with docs/sitl.md's
// parameters: ch7 above 1700 us arms (RC_MAP_ARM_SW), the motors idle on the ground until
// the throttle stick first asks to climb; the stick is a climb rate, 3 m/s up and 1.5 m/s
// down at full (MPC_Z_VEL_MAX_UP, _DN) outside 1450..1550 us (MPC_HOLD_DZ), with
// MPC_Z_MAN_EXPO's 0.6 (1700 us: 0.47 m/s); roll and pitch
// sticks an angle, 30 deg at full; yaw holds the heading at arming.

#include <netinet/tcp.h>
#include <poll.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "standin_common.hpp"

namespace {

using namespace standin;

std::uint16_t crc_accumulate(std::uint8_t b, std::uint16_t crc) {
  std::uint8_t t = static_cast<std::uint8_t>(b ^ (crc & 0xff));
  t = static_cast<std::uint8_t>(t ^ (t << 4));
  return static_cast<std::uint16_t>((crc >> 8) ^ (t << 8) ^ (t << 3) ^ (t >> 4));
}

// CRC_EXTRA of the messages it reads and writes (common.xml, as mavgen computes it).
int crc_extra(std::uint32_t id) {
  switch (id) {
    case 0: return 50;     // HEARTBEAT
    case 65: return 118;   // RC_CHANNELS
    case 93: return 47;    // HIL_ACTUATOR_CONTROLS
    case 107: return 108;  // HIL_SENSOR
    case 113: return 124;  // HIL_GPS
    case 115: return 4;    // HIL_STATE_QUATERNION
    default: return -1;
  }
}

std::uint64_t u64(const unsigned char* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}
std::int32_t i32(const unsigned char* p) {
  return static_cast<std::int32_t>(p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<std::uint32_t>(p[3]) << 24));
}
int u16(const unsigned char* p) { return p[0] | (p[1] << 8); }
std::int16_t i16(const unsigned char* p) { return static_cast<std::int16_t>(u16(p)); }
float f32(const unsigned char* p) {
  const std::uint32_t bits = static_cast<std::uint32_t>(i32(p));
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

// One MAVLink 2 frame, its payload written in full (no zeros cut: a receiver must take both).
std::vector<unsigned char> frame(std::uint32_t id, std::uint8_t seq, const std::vector<unsigned char>& payload) {
  const unsigned char header[10] = {0xFD, static_cast<unsigned char>(payload.size()), 0, 0, seq, 1, 1,
                                    static_cast<unsigned char>(id), static_cast<unsigned char>(id >> 8),
                                    static_cast<unsigned char>(id >> 16)};
  std::vector<unsigned char> f;
  f.reserve(sizeof header + payload.size() + 2);
  for (unsigned char b : header) f.push_back(b);
  for (unsigned char b : payload) f.push_back(b);
  std::uint16_t crc = 0xFFFF;
  for (std::size_t i = 1; i < f.size(); ++i) crc = crc_accumulate(f[i], crc);
  crc = crc_accumulate(static_cast<std::uint8_t>(crc_extra(id)), crc);
  f.push_back(static_cast<unsigned char>(crc & 0xff));
  f.push_back(static_cast<unsigned char>(crc >> 8));
  return f;
}

void put(std::vector<unsigned char>& out, const void* value, std::size_t size) {
  const auto* b = static_cast<const unsigned char*>(value);
  out.insert(out.end(), b, b + size);
}

// HIL_ACTUATOR_CONTROLS: time_usec, flags, controls[16], mode (wire order).
std::vector<unsigned char> controls(std::uint64_t time_usec, const std::array<double, 4>& u, bool armed) {
  std::vector<unsigned char> p;
  const std::uint64_t flags = 1;  // lockstep
  put(p, &time_usec, 8);
  put(p, &flags, 8);
  for (int i = 0; i < 16; ++i) {
    const float c = i < 4 ? static_cast<float>(u[static_cast<std::size_t>(i)]) : 0.0F;
    put(p, &c, 4);
  }
  p.push_back(armed ? 128 : 0);
  return p;
}

struct Vehicle {
  NedState state;
  bool have_origin = false;
  double lat0 = 0.0, lon0 = 0.0, alt0 = 0.0;  // the first truth's place [deg], [m]
};

// HIL_STATE_QUATERNION: attitude, rates, and the place as metres from the first one.
void read_truth(const unsigned char* p, Vehicle& v) {
  for (int i = 0; i < 4; ++i) v.state.q[i] = f32(p + 8 + 4 * i);
  const double lat = i32(p + 36) * 1e-7, lon = i32(p + 40) * 1e-7, alt = i32(p + 44) * 1e-3;
  if (!v.have_origin) v.have_origin = true, v.lat0 = lat, v.lon0 = lon, v.alt0 = alt;
  const double earth_m = 6378137.0, rad = kPi / 180.0;
  v.state.position[0] = (lat - v.lat0) * rad * earth_m;
  v.state.position[1] = (lon - v.lon0) * rad * earth_m * std::cos(v.lat0 * rad);
  v.state.position[2] = -(alt - v.alt0);
  for (int i = 0; i < 3; ++i) v.state.velocity[i] = i16(p + 48 + 2 * i) / 100.0;
}

// RC_CHANNELS: time_boot_ms, chan1..18 (AETR, ch5 the mode, ch7 the arm switch), chancount, rssi.
Sticks read_rc(const unsigned char* p) {
  const auto channel = [p](int i) { return u16(p + 4 + 2 * i); };
  return {channel(0), channel(1), channel(2), channel(6) > 1700, false};
}

// Altitude mode's stick; the motors in quadsim's order, as docs/sitl.md's CA_ROTOR*
// parameters place them: 1 front CCW, 2 right CW, 3 back CCW, 4 left CW.
HoldPilot px4_pilot() { return HoldPilot({3.0, 1.5, 50.0, 0.6}, {{0, -1, 0, 1}, {1, 0, -1, 0}, {1, -1, 1, -1}}, 0.05); }

int connect_to(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  const sockaddr_in a = loopback(port);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  const int yes = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
  return fd;
}

void send_all(int fd, const std::vector<unsigned char>& bytes) {
  for (std::size_t at = 0; at < bytes.size();) {
    const ssize_t n = ::send(fd, bytes.data() + at, bytes.size() - at, MSG_NOSIGNAL);
    if (n <= 0) return;
    at += static_cast<std::size_t>(n);
  }
}

// One connection: frames in, an answer to each HIL_SENSOR, until quadsim closes it.
void serve(int fd) {
  Vehicle vehicle;
  HoldPilot pilot = px4_pilot();
  Sticks sticks;
  std::uint8_t seq = 0;
  send_all(fd, frame(0, seq++, {0, 0, 0, 0, 2, 12, 0, 3, 3}));  // HEARTBEAT: a quadrotor, PX4, active
  std::vector<unsigned char> in;
  unsigned char buffer[4096];
  while (!g_stop) {
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) return;
    in.insert(in.end(), buffer, buffer + n);
    std::size_t at = 0;
    while (true) {
      while (at < in.size() && in[at] != 0xFD) ++at;
      if (in.size() - at < 12 || in.size() - at < 12u + in[at + 1]) break;  // a frame not all here yet
      const std::size_t length = in[at + 1];
      const std::uint32_t id = in[at + 7] | (in[at + 8] << 8) | (static_cast<std::uint32_t>(in[at + 9]) << 16);
      std::uint16_t crc = 0xFFFF;
      for (std::size_t i = at + 1; i < at + 10 + length; ++i) crc = crc_accumulate(in[i], crc);
      if (crc_extra(id) < 0 || u16(&in[at + 10 + length]) != crc_accumulate(static_cast<std::uint8_t>(crc_extra(id)), crc)) {
        ++at;  // not a frame it can check: look again from the next byte
        continue;
      }
      unsigned char p[255] = {};  // the payload, the cut zeros restored
      std::memcpy(p, &in[at + 10], length);
      at += 12 + length;
      if (id == 115) read_truth(p, vehicle);
      if (id == 65) sticks = read_rc(p);
      if (id == 107) {  // HIL_SENSOR: time_usec, then the accelerometer and the gyro (FRD)
        vehicle.state.t = u64(p) * 1e-6;
        for (int i = 0; i < 3; ++i) vehicle.state.gyro[i] = f32(p + 20 + 4 * i);
        const std::array<double, 4> u = vehicle.have_origin ? pilot.fly(vehicle.state, sticks) : std::array<double, 4>{};
        send_all(fd, frame(93, seq++, controls(u64(p), u, sticks.armed)));
      }
    }
    in.erase(in.begin(), in.begin() + static_cast<std::ptrdiff_t>(at));
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int port = option(argc, argv, "--port", 4560), idle_exit_s = option(argc, argv, "--idle-exit-s", 30);
  stop_on_signals();
  for (int idle_ms = 0; !g_stop && idle_ms < idle_exit_s * 1000;) {
    const int fd = connect_to(port);
    if (fd < 0) {  // no simulator yet: try again, as PX4 does
      ::usleep(10000);
      idle_ms += 10;
      continue;
    }
    serve(fd);
    ::close(fd);
    idle_ms = 0;
  }
  return 0;
}
