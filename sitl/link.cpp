#include "quadsim/sitl/link.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <thread>

namespace quadsim {

namespace {

constexpr Range kMicroseconds{800.0, 2200.0};  // what an RC receiver reports, with margin

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

void describe(Binder& b, LinkTimeouts& t) {
  b(t.connect_s, {"connect_s", "s", kPositive, "wall time to wait for the firmware's first answer (it may be starting)"});
  b(t.reply_s, {"reply_s", "s", kPositive, "wall time to wait for each later answer; then the run stops, controller_lost"});
  b(t.resend_s, {"resend_s", "s", kPositive,
                 "a request unanswered this long (wall time) is sent again (Betaflight; ArduPilot repeats its own "
                 "frame, PX4's TCP loses nothing)"});
}

void describe(Binder& b, BetaflightLinkParams& p) {
  b(p.firmware_address, {"firmware_address", "-", kAny, "IPv4 address where betaflight_SITL listens"});
  b(p.state_port, {"state_port", "-", kPortRange, "its fdm_packet port (sitl.c PORT_STATE)"});
  b(p.rc_port, {"rc_port", "-", kPortRange, "its rc_packet port (PORT_RC)"});
  b(p.bind_address, {"bind_address", "-", kAny, "IPv4 address quadsim listens on for the motors; 127.0.0.1: this machine only"});
  b(p.motor_port, {"motor_port", "-", kPortRange, "where the firmware sends its servo_packet (PORT_PWM)"});
  b(p.real_time_factor, {"real_time_factor", "-", kNonNegative,
                         "send no faster than this many times real time, so that the firmware's clock (its wall clock "
                         "scaled by the packets' rate) keeps simulated time; 0: as fast as it answers"});
  describe_rc(b, p.rc_us,
              "the sticks: rows [t_s, ch1..ch8] (AETR, AUX1..AUX4), or {file: CSV} with the header t,ch1,...,ch8; "
              "linear between rows, held outside; channels 9..16 read 1000");
}

void describe(Binder& b, ArduPilotLinkParams& p) {
  b(p.bind_address, {"bind_address", "-", kAny, "IPv4 address quadsim listens on for the servo packets; 127.0.0.1: this machine only"});
  b(p.physics_port, {"physics_port", "-", kPortRange, "where the firmware sends its servo packets (--sim-port-out; 9002 + 10 x instance)"});
  b(p.firmware_address, {"firmware_address", "-", kAny, "IPv4 address of the firmware's RC receiver"});
  b(p.rc_port, {"rc_port", "-", kPortRange, "its RC receiver's port (--rc-in-port; 5501 + 10 x instance)"});
  b(p.pwm_min_us, {"pwm_min_us", "us", kMicroseconds, "the output width that stops a rotor (MOT_PWM_MIN)"});
  b(p.pwm_max_us, {"pwm_max_us", "us", kMicroseconds, "the output width for w_max (MOT_PWM_MAX)"});
  describe_rc(b, p.rc_us,
              "the sticks: rows [t_s, ch1..ch8] (roll, pitch, throttle, yaw, then the flight mode and switches "
              "the firmware's parameters give ch5..ch8), or {file: CSV} with the header t,ch1,...,ch8; linear "
              "between rows, held outside");
}

// The sticks: rows [t_s, ch1..ch8] [us], whatever the stack calls the channels.
void describe_rc(Binder& b, TimedTable& rc_us, std::string_view doc) {
  b(rc_us, {"rc_us", "s, us", kAny, doc, Presence::required}, 9, "t,ch1,ch2,ch3,ch4,ch5,ch6,ch7,ch8", kMicroseconds);
}

// Channels 1..8 at t [us].
std::array<std::uint16_t, 8> sticks_at(const TimedTable& rc_us, double t_s) {
  std::array<std::uint16_t, 8> out{};
  const std::vector<double> sticks = values_at(rc_us, t_s);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<std::uint16_t>(std::lround(sticks[i]));
  return out;
}

ControllerCounters LinkCounters::named(std::span<const PacketFault> kinds) const {
  ControllerCounters out{{"exchanges", exchanges}, {"resends", resends}, {"stale", stale}};
  for (PacketFault kind : kinds) {
    const auto i = static_cast<std::size_t>(kind);
    out.emplace_back(EnumNames<PacketFault>::names[i], faults[i]);
  }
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
  const auto sticks = sticks_at(params_.rc_us, t_s);
  std::copy(sticks.begin(), sticks.end(), rc.begin());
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
    if (const std::optional<Datagram> datagram = socket_.receive(buffer, std::max(wait_s, 0.0))) {
      const auto decoded = decode_motors(buffer, datagram->length);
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

ArduPilotLink::ArduPilotLink(const ArduPilotLinkParams& params, const LinkTimeouts& timeouts)
    : params_(params),
      timeouts_(timeouts),
      physics_at_{params.bind_address, params.physics_port},
      rc_to_{params.firmware_address, params.rc_port},
      socket_(physics_at_) {}

ArduPilotServo ArduPilotLink::exchange(double t_s, const SensorReadings& sensors) {
  try {
    return lockstep(t_s, sensors);
  } catch (const WaitInterrupted& e) {
    throw ControllerLost(std::string(e.what()) + " while waiting for ardupilot's servo packet on " +
                         to_string(physics_at_));
  }
}

std::optional<ArduPilotServo> ArduPilotLink::next_servo(double timeout_s) {
  std::array<std::uint8_t, kArduPilotServoMaxBytes> buffer{};
  const Clock::time_point start = Clock::now();
  for (;;) {
    const double left_s = timeout_s - seconds_since(start);
    const std::optional<Datagram> datagram = socket_.receive(buffer, std::max(left_s, 0.0));
    if (!datagram) return std::nullopt;
    const auto decoded = decode_servo(buffer, datagram->length);
    const auto* servo = std::get_if<ArduPilotServo>(&decoded);
    // By address: a restarted firmware sends from a new port, and is caught by its count.
    const bool from_firmware = !firmware_ || datagram->from.address == firmware_->address;
    if (servo && from_firmware) {
      if (!firmware_) firmware_ = datagram->from;
      return *servo;
    }
    ++counters_.faults[static_cast<std::size_t>(servo ? PacketFault::other_sender : std::get<PacketFault>(decoded))];
    if (left_s <= 0.0) return std::nullopt;
  }
}

void ArduPilotLink::connect() {
  const std::optional<ArduPilotServo> hello = next_servo(timeouts_.connect_s);
  if (!hello) {
    std::ostringstream why;
    why << "ardupilot sent no servo packet to " << to_string(physics_at_) << " within " << timeouts_.connect_s
        << " s of wall time (is it running with --model JSON, and its --sim-port-out " << params_.physics_port << "?)";
    throw ControllerLost(why.str());
  }
  last_frame_ = hello->frame_count;
  // It repeats the frame once a second until answered: the ones queued meanwhile are the same.
  while (const auto repeat = next_servo(0.0)) last_frame_ = repeat->frame_count;
}

ArduPilotServo ArduPilotLink::lockstep(double t_s, const SensorReadings& sensors) {
  if (!firmware_) {
    connect();
  } else {
    while (next_servo(0.0)) ++counters_.stale;
  }
  socket_.send_to(rc_to_, encode_rc(sticks_at(params_.rc_us, t_s)));
  const std::string state = encode_state(ardupilot_state(t_s, sensors));
  const std::span<const std::uint8_t> line(reinterpret_cast<const std::uint8_t*>(state.data()), state.size());
  socket_.send_to(*firmware_, line);
  const Clock::time_point start = Clock::now();
  while (const std::optional<ArduPilotServo> servo = next_servo(timeouts_.reply_s - seconds_since(start))) {
    if (servo->frame_count > last_frame_) {
      last_frame_ = servo->frame_count;
      ++counters_.exchanges;
      return *servo;
    }
    if (servo->frame_count < last_frame_) {
      std::ostringstream why;
      why << "ardupilot restarted: its frame_count went from " << last_frame_ << " to " << servo->frame_count
          << " after " << counters_.exchanges << " exchanges";
      throw ControllerLost(why.str());
    }
    socket_.send_to(*firmware_, line);  // the same frame again: it has not had this state
    ++counters_.resends;
  }
  std::ostringstream why;
  why << "ardupilot sent no servo packet to " << to_string(physics_at_) << " within " << timeouts_.reply_s
      << " s of wall time (its state to " << to_string(*firmware_) << ", after " << counters_.exchanges
      << " exchanges)";
  throw ControllerLost(why.str());
}

}  // namespace quadsim
