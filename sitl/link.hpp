#pragma once
// A flight controller in another process, in lockstep with the world (docs/sitl.md):
// quadsim is the clock. Each exchange sends the firmware its inputs for simulated time t
// and waits for its answer before the world steps on. A firmware that does not answer
// within the timeout (wall time) ends the run cleanly (ControllerLost); a datagram that
// is not an answer is counted, never trusted.

#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <string>
#include <vector>

#include "quadsim/engine/input.hpp"
#include "quadsim/fields/fields.hpp"
#include "quadsim/sitl/ardupilot.hpp"
#include "quadsim/sitl/betaflight.hpp"
#include "quadsim/sitl/mavlink.hpp"
#include "quadsim/sitl/px4.hpp"
#include "quadsim/sitl/sockets.hpp"

namespace quadsim {

inline constexpr Range kPortRange{1.0, 65535.0};

// How long quadsim waits for a firmware, in wall time.
struct LinkTimeouts {
  double connect_s = 30.0;  // for its first answer: the firmware may still be starting [s]
  double reply_s = 5.0;     // for every later one [s]
  double resend_s = 0.5;    // a request unanswered this long is sent again (a lost datagram) [s];
                            // ArduPilot repeats its own frame instead, and is answered again;
                            // PX4's TCP loses nothing
};
void describe(Binder& b, LinkTimeouts& t);

// Betaflight's ports (its sitl.c), and the RC sticks quadsim plays to it.
struct BetaflightLinkParams {
  std::string firmware_address = "127.0.0.1";  // where betaflight_SITL listens
  std::int64_t state_port = 9003;              // its fdm_packet port
  std::int64_t rc_port = 9004;                 // its rc_packet port
  std::string bind_address = "127.0.0.1";      // where quadsim listens for its motors
  std::int64_t motor_port = 9002;              // its servo_packet port
  // Betaflight's clock is its wall clock scaled by the rate at which the packets'
  // timestamps advance (sitl.c, simRate): exchanges at an even wall-clock pace keep it on
  // simulated time. Sends no faster than this many times real time; 0: as fast as the
  // firmware answers (the stand-in, whose clock is the packets') [-].
  double real_time_factor = 0.0;
  // Rows [t_s, ch1..ch8] in microseconds (AETR, then AUX1..AUX4), linear between rows;
  // channels 9..16 read 1000.
  TimedTable rc_us;
};
void describe(Binder& b, BetaflightLinkParams& p);

// ArduPilot's ports (its SITL_cmdline.cpp; instance N adds 10 N to each), and the RC
// sticks quadsim plays to its simulated receiver.
struct ArduPilotLinkParams {
  std::string bind_address = "127.0.0.1";  // where quadsim listens for the servo packets
  std::int64_t physics_port = 9002;        // --sim-port-out: where the firmware sends them
  std::string firmware_address = "127.0.0.1";
  std::int64_t rc_port = 5501;  // --rc-in-port: its RC receiver
  double pwm_min_us = 1000.0;   // MOT_PWM_MIN: an output at this width stops the rotor [us]
  double pwm_max_us = 2000.0;   // MOT_PWM_MAX: full speed, w_max [us]
  // Rows [t_s, ch1..ch8] in microseconds (roll, pitch, throttle, yaw, then ch5..ch8: the
  // flight mode and the switches the firmware's parameters give them), linear between rows.
  TimedTable rc_us;
};
void describe(Binder& b, ArduPilotLinkParams& p);

// PX4's simulator port (simulator_mavlink: PX4 connects to it; instance N to 4560 + N),
// and the RC sticks quadsim plays to it as RC_CHANNELS.
struct Px4LinkParams {
  std::string bind_address = "127.0.0.1";  // where quadsim listens for PX4's connection
  std::int64_t port = 4560;                // its TCP port
  // Rows [t_s, ch1..ch8] in microseconds, as PX4's RC_MAP_* parameters map them (docs/sitl.md).
  TimedTable rc_us;
};
void describe(Binder& b, Px4LinkParams& p);

// The sticks, as every stack's `rc_us` has them: rows [t_s, ch1..ch8] [us], whatever the
// stack calls the channels (`doc` says), and channels 1..8 at t, linear between rows.
void describe_rc(Binder& b, TimedTable& rc_us, std::string_view doc);
std::array<std::uint16_t, 8> sticks_at(const TimedTable& rc_us, double t_s);

// The counters of a link, in summary.json's controller_counters.
struct LinkCounters {
  std::int64_t exchanges = 0;  // answers taken, one per control tick
  std::int64_t resends = 0;    // requests sent again (Betaflight: after resend_s; ArduPilot: to a repeated frame)
  std::int64_t stale = 0;      // datagrams already waiting before a request (late answers to a resend)
  std::array<std::int64_t, EnumNames<PacketFault>::names.size()> faults{};  // by PacketFault
  // The counters, with the faults that the stack's decoder and link can find.
  ControllerCounters named(std::span<const PacketFault> kinds) const;
};

class BetaflightLink {
 public:
  // Binds the motor port; throws std::runtime_error naming the endpoint it cannot bind.
  BetaflightLink(const BetaflightLinkParams& params, const LinkTimeouts& timeouts);
  // One exchange at t: the RC channels and the sensors out, the motors' throttles back.
  // Throws ControllerLost when no servo_packet answers within the timeout.
  BetaflightMotors exchange(double t_s, const SensorReadings& sensors);
  ControllerCounters counters() const { return counters_.named(kBetaflightFaults); }

 private:
  BetaflightMotors lockstep(double t_s, const SensorReadings& sensors);
  void send_request(double t_s, const BetaflightFdmPacket& fdm) const;
  BetaflightRc rc_at(double t_s) const;

  BetaflightLinkParams params_;
  LinkTimeouts timeouts_;
  Endpoint state_to_, rc_to_, motors_at_;
  UdpSocket socket_;
  GpsMirror first_fix_;
  LinkCounters counters_;
  std::optional<std::pair<double, std::chrono::steady_clock::time_point>> last_sent_;  // (t_s, when)
};

// ArduPilot's link: the firmware is the client. Its first servo packet (it sends one a
// second until someone answers) names its address; each exchange then sends the RC and
// the state at t, and takes the next frame as the answer. A repeated frame means the state
// was lost: it is sent again. A frame count that goes back means the firmware restarted:
// the flight is over (ControllerLost).
class ArduPilotLink {
 public:
  // Binds the physics port; throws std::runtime_error naming the endpoint it cannot bind.
  ArduPilotLink(const ArduPilotLinkParams& params, const LinkTimeouts& timeouts);
  ArduPilotServo exchange(double t_s, const SensorReadings& sensors);
  ControllerCounters counters() const { return counters_.named(kArduPilotFaults); }

 private:
  void connect();
  ArduPilotServo lockstep(double t_s, const SensorReadings& sensors);
  // The next servo packet from the firmware within timeout_s, the faults on the way
  // counted; nullopt when none comes.
  std::optional<ArduPilotServo> next_servo(double timeout_s);

  ArduPilotLinkParams params_;
  LinkTimeouts timeouts_;
  Endpoint physics_at_, rc_to_;
  UdpSocket socket_;
  std::optional<Endpoint> firmware_;  // where its servo packets come from, once one has
  std::uint32_t last_frame_ = 0;
  LinkCounters counters_;
};

// PX4's link: PX4 connects; each exchange sends HIL_SENSOR at t (PX4's lockstep clock
// moves to it), HIL_GPS when the GPS has a new fix, HIL_STATE_QUATERNION, RC_CHANNELS, and
// a HEARTBEAT each simulated second, then waits for the HIL_ACTUATOR_CONTROLS its loops
// produce for that sample. Until PX4 has sent its first (its modules are starting), an
// exchange waits at most one control period of wall time, and the rotors stay still.
class Px4Link {
 public:
  // Listens on the port; throws std::runtime_error naming the endpoint it cannot bind.
  Px4Link(const Px4LinkParams& params, const LinkTimeouts& timeouts, double control_period_s, Geodetic site_origin);
  // The outputs for t; nullopt while PX4 is starting. Throws ControllerLost.
  std::optional<HilActuatorControls> exchange(double t_s, const SensorReadings& sensors);
  ControllerCounters counters() const;

 private:
  void connect();
  void send(std::uint32_t message_id, std::vector<std::uint8_t> payload);
  void send_sample(double t_s, const SensorReadings& sensors);
  // The next HIL_ACTUATOR_CONTROLS within timeout_s (the other messages read on the way).
  std::optional<HilActuatorControls> next_controls(double timeout_s);
  [[noreturn]] void lost(const std::string& why) const;

  Px4LinkParams params_;
  LinkTimeouts timeouts_;
  double control_period_s_;
  Geodetic site_origin_;
  Endpoint listen_at_;
  TcpListener listener_;
  std::optional<TcpStream> stream_;
  MavlinkReader reader_;
  std::uint8_t sequence_ = 0;
  std::optional<std::chrono::steady_clock::time_point> connected_;
  bool answering_ = false;  // PX4 has sent its first HIL_ACTUATOR_CONTROLS
  double last_heartbeat_s_ = -1.0, last_gps_s_ = -1.0, last_mag_s_ = -1.0, last_baro_s_ = -1.0;
  LinkCounters counters_;
};

}  // namespace quadsim
