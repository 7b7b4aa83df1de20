#include "quadsim/sitl/link.hpp"

#include <chrono>
#include <cmath>
#include <sstream>
#include <thread>

namespace quadsim {

namespace {

constexpr Range kPort{1.0, 65535.0};
constexpr Range kMicroseconds{800.0, 2200.0};  // what an RC receiver reports, with margin

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

void describe(Binder& b, LinkTimeouts& t) {
  b(t.connect_s, {"connect_s", "s", kPositive, "wall time to wait for the firmware's first answer (it may be starting)"});
  b(t.reply_s, {"reply_s", "s", kPositive, "wall time to wait for each later answer; then the run stops, controller_lost"});
  b(t.resend_s, {"resend_s", "s", kPositive, "a request unanswered this long (wall time) is sent again"});
}

void describe(Binder& b, BetaflightLinkParams& p) {
  b(p.firmware_address, {"firmware_address", "-", kAny, "IPv4 address where betaflight_SITL listens"});
  b(p.state_port, {"state_port", "-", kPort, "its fdm_packet port (sitl.c PORT_STATE)"});
  b(p.rc_port, {"rc_port", "-", kPort, "its rc_packet port (PORT_RC)"});
  b(p.bind_address, {"bind_address", "-", kAny, "IPv4 address quadsim listens on for the motors; 127.0.0.1: this machine only"});
  b(p.motor_port, {"motor_port", "-", kPort, "where the firmware sends its servo_packet (PORT_PWM)"});
  b(p.real_time_factor, {"real_time_factor", "-", kNonNegative,
                         "send no faster than this many times real time, so that the firmware's clock (its wall clock "
                         "scaled by the packets' rate) keeps simulated time; 0: as fast as it answers"});
  b(p.rc_us,
    {"rc_us", "s, us", kAny,
     "the sticks: rows [t_s, ch1..ch8] (AETR, AUX1..AUX4), or {file: CSV} with the header t,ch1,...,ch8; linear "
     "between rows, held outside; channels 9..16 read 1000",
     Presence::required},
    9, "t,ch1,ch2,ch3,ch4,ch5,ch6,ch7,ch8", kMicroseconds);
}

ControllerCounters LinkCounters::named() const {
  ControllerCounters out{{"exchanges", exchanges}, {"resends", resends}, {"stale", stale}};
  for (std::size_t i = 0; i < faults.size(); ++i) out.emplace_back(EnumNames<PacketFault>::names[i], faults[i]);
  return out;
}

BetaflightLink::BetaflightLink(const BetaflightLinkParams& params, const LinkTimeouts& timeouts)
    : params_(params),
      timeouts_(timeouts),
      state_to_{params.firmware_address, params.state_port},
      rc_to_{params.firmware_address, params.rc_port},
      motors_at_{params.bind_address, params.motor_port},
      socket_(motors_at_) {}

BetaflightRc BetaflightLink::rc_at(double t_s) const {
  BetaflightRc rc;
  rc.fill(1000);
  const std::vector<double> sticks = values_at(params_.rc_us, t_s);
  for (std::size_t i = 0; i < sticks.size(); ++i) rc[i] = static_cast<std::uint16_t>(std::lround(sticks[i]));
  return rc;
}

void BetaflightLink::send_request(double t_s, const BetaflightFdmPacket& fdm) const {
  socket_.send_to(rc_to_, encode_rc(t_s, rc_at(t_s)));
  socket_.send_to(state_to_, fdm);
}

BetaflightMotors BetaflightLink::exchange(double t_s, const SensorReadings& sensors) {
  try {
    return lockstep(t_s, sensors);
  } catch (const WaitInterrupted& e) {
    // The run is being stopped (run() reports it so, not as a lost controller).
    throw ControllerLost(std::string(e.what()) + " while waiting for betaflight's servo_packet on " +
                         to_string(motors_at_));
  }
}

BetaflightMotors BetaflightLink::lockstep(double t_s, const SensorReadings& sensors) {
  std::array<std::uint8_t, kBetaflightMotorBytes> buffer{};
  while (socket_.receive(buffer, 0.0)) ++counters_.stale;  // late answers to a resend: not this tick's
  const BetaflightFdmPacket fdm = encode_fdm(betaflight_fdm(t_s, sensors, first_fix_));
  if (last_sent_ && params_.real_time_factor > 0.0) {
    std::this_thread::sleep_until(last_sent_->second + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                                                           (t_s - last_sent_->first) / params_.real_time_factor)));
  }
  last_sent_.emplace(t_s, Clock::now());
  send_request(t_s, fdm);
  const double timeout_s = counters_.exchanges == 0 ? timeouts_.connect_s : timeouts_.reply_s;
  const Clock::time_point start = Clock::now();
  Clock::time_point sent = start;
  for (;;) {
    const double waited_s = seconds_since(start);
    if (waited_s >= timeout_s) break;
    const double wait_s = std::min(timeout_s - waited_s, timeouts_.resend_s - seconds_since(sent));
    if (const std::optional<std::size_t> length = socket_.receive(buffer, std::max(wait_s, 0.0))) {
      const auto decoded = decode_motors(buffer, *length);
      if (const auto* motors = std::get_if<BetaflightMotors>(&decoded)) {
        ++counters_.exchanges;
        return *motors;
      }
      ++counters_.faults[static_cast<std::size_t>(std::get<PacketFault>(decoded))];
    } else if (seconds_since(sent) >= timeouts_.resend_s && seconds_since(start) < timeout_s) {
      send_request(t_s, fdm);
      sent = Clock::now();
      ++counters_.resends;
    }
  }
  std::ostringstream why;
  why << "betaflight sent no servo_packet to " << to_string(motors_at_) << " within " << timeout_s
      << " s of wall time (fdm_packet to " << to_string(state_to_) << ", after " << counters_.exchanges
      << " exchanges)";
  throw ControllerLost(why.str());
}

}  // namespace quadsim
