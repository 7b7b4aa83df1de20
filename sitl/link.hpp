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
#include <utility>
#include <string>
#include <vector>

#include "quadsim/engine/input.hpp"
#include "quadsim/fields/fields.hpp"
#include "quadsim/sitl/betaflight.hpp"
#include "quadsim/sitl/udp.hpp"

namespace quadsim {

// How long quadsim waits for a firmware, in wall time.
struct LinkTimeouts {
  double connect_s = 30.0;  // for its first answer: the firmware may still be starting [s]
  double reply_s = 5.0;     // for every later one [s]
  double resend_s = 0.5;    // a request unanswered this long is sent again (a lost datagram) [s]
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

// The counters of a link, in summary.json's controller_counters.
struct LinkCounters {
  std::int64_t exchanges = 0;  // answers taken, one per control tick
  std::int64_t resends = 0;    // requests sent again after resend_s without an answer
  std::int64_t stale = 0;      // datagrams already waiting before a request (late answers to a resend)
  std::array<std::int64_t, 3> faults{};  // by PacketFault: short, oversized, non-finite
  ControllerCounters named() const;
};

class BetaflightLink {
 public:
  // Binds the motor port; throws std::runtime_error naming the endpoint it cannot bind.
  BetaflightLink(const BetaflightLinkParams& params, const LinkTimeouts& timeouts);
  // One exchange at t: the RC channels and the sensors out, the motors' throttles back.
  // Throws ControllerLost when no servo_packet answers within the timeout.
  BetaflightMotors exchange(double t_s, const SensorReadings& sensors);
  const LinkCounters& counters() const { return counters_; }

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

}  // namespace quadsim
