// PX4's link (sitl/link.hpp): MAVLink 2 over the TCP connection PX4 opens, in lockstep on
// HIL_SENSOR's time_usec, as PX4's simulator_mavlink and its Gazebo bridges speak it.

#include <array>
#include <sstream>

#include "quadsim/sitl/link.hpp"

namespace quadsim {

namespace {

using Clock = std::chrono::steady_clock;

constexpr std::uint8_t kQuadsimSystemId = 1, kQuadsimComponentId = 51;  // a simulator, as Gazebo's bridge
constexpr std::uint32_t kHeartbeat = 0, kRcChannels = 65, kHilActuatorControls = 93, kHilSensor = 107,
                        kHilGps = 113, kHilStateQuaternion = 115;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

RcChannels rc_channels(double t_s, const TimedTable& rc_us) {
  RcChannels rc;
  rc.time_boot_ms = static_cast<std::uint32_t>(t_s * 1000.0);
  const auto sticks = sticks_at(rc_us, t_s);
  std::copy(sticks.begin(), sticks.end(), rc.channels_us.begin());
  rc.chancount = static_cast<std::uint8_t>(sticks.size());
  return rc;
}

}  // namespace

void describe(Binder& b, Px4LinkParams& p) {
  b(p.bind_address, {"bind_address", "-", kAny, "IPv4 address quadsim listens on for PX4; 127.0.0.1: this machine only"});
  b(p.port, {"port", "-", kPortRange, "the TCP port PX4's simulator_mavlink connects to (4560 + instance)"});
  describe_rc(b, p.rc_us,
              "the sticks: rows [t_s, ch1..ch8] as RC_MAP_* maps them (docs/sitl.md), or {file: CSV} with the header "
              "t,ch1,...,ch8; linear between rows, held outside; sent as RC_CHANNELS");
}

Px4Link::Px4Link(const Px4LinkParams& params, const LinkTimeouts& timeouts, double control_period_s,
                 Geodetic site_origin)
    : params_(params),
      timeouts_(timeouts),
      control_period_s_(control_period_s),
      site_origin_(site_origin),
      listen_at_{params.bind_address, params.port},
      listener_(listen_at_) {}

ControllerCounters Px4Link::counters() const {
  ControllerCounters out = counters_.named(std::array{PacketFault::non_finite, PacketFault::bad_crc,
                                                      PacketFault::unknown_message});
  out.emplace_back("stray_bytes", reader_.skipped_bytes());
  return out;
}

void Px4Link::lost(const std::string& why) const {
  std::ostringstream out;
  out << "px4 " << why << " (TCP " << to_string(listen_at_) << ", after " << counters_.exchanges << " exchanges)";
  throw ControllerLost(out.str());
}

void Px4Link::connect() {
  stream_ = listener_.accept(timeouts_.connect_s);
  if (!stream_) {
    std::ostringstream why;
    why << "did not connect within " << timeouts_.connect_s << " s of wall time (is it running, its simulator_mavlink on "
        << "this port?)";
    lost(why.str());
  }
  connected_ = Clock::now();
}

void Px4Link::send(std::uint32_t message_id, std::vector<std::uint8_t> payload) {
  const MavlinkFrame frame{sequence_++, kQuadsimSystemId, kQuadsimComponentId, message_id, std::move(payload)};
  if (!stream_->send(encode_frame(frame))) lost("closed the connection");
}

void Px4Link::send_sample(double t_s, const SensorReadings& s) {
  const bool fresh_mag = s.mag.t_s != last_mag_s_, fresh_baro = s.baro.t_s != last_baro_s_;
  last_mag_s_ = s.mag.t_s, last_baro_s_ = s.baro.t_s;
  if (t_s - last_heartbeat_s_ >= 1.0 || last_heartbeat_s_ < 0.0) {
    send(kHeartbeat, heartbeat_payload());
    last_heartbeat_s_ = t_s;
  }
  send(kHilSensor, payload(px4_hil_sensor(t_s, s, fresh_mag, fresh_baro)));
  if (s.gps.t_s != last_gps_s_) {
    send(kHilGps, payload(px4_hil_gps(t_s, s.gps)));
    last_gps_s_ = s.gps.t_s;
  }
  send(kHilStateQuaternion, payload(px4_hil_state(t_s, s, site_origin_)));
  send(kRcChannels, payload(rc_channels(t_s, params_.rc_us)));
}

std::optional<HilActuatorControls> Px4Link::next_controls(double timeout_s) {
  std::array<std::uint8_t, 4096> buffer{};
  const Clock::time_point start = Clock::now();
  for (;;) {
    while (const std::optional<MavlinkFrame> frame = reader_.next()) {
      if (frame->message_id != kHilActuatorControls) continue;  // its heartbeats and commands
      if (auto controls = decode_hil_actuator_controls(frame->payload)) return controls;
      ++counters_.faults[static_cast<std::size_t>(PacketFault::non_finite)];
    }
    const double left_s = timeout_s - seconds_since(start);
    const std::optional<std::size_t> n = stream_->receive(buffer, std::max(left_s, 0.0));
    if (!n) return std::nullopt;
    if (*n == 0) lost("closed the connection");
    reader_.feed(std::span(buffer).first(*n));
    counters_.faults[static_cast<std::size_t>(PacketFault::bad_crc)] = reader_.bad_crc();
    counters_.faults[static_cast<std::size_t>(PacketFault::unknown_message)] = reader_.unknown_messages();
  }
}

std::optional<HilActuatorControls> Px4Link::exchange(double t_s, const SensorReadings& sensors) {
  try {
    if (!stream_) connect();
    send_sample(t_s, sensors);
    const std::uint64_t sample_usec = px4_time_usec(t_s);
    const Clock::time_point sent = Clock::now();
    // Starting: a control period of wall time at most, as a simulator runs in real time
    // until the firmware answers; then each sample waits for its answer.
    const double wait_s = answering_ ? timeouts_.reply_s : control_period_s_;
    while (const std::optional<HilActuatorControls> controls = next_controls(wait_s - seconds_since(sent))) {
      if (controls->time_usec < sample_usec) {  // an answer to an earlier sample
        ++counters_.stale;
        continue;
      }
      answering_ = true;
      ++counters_.exchanges;
      return controls;
    }
    if (answering_) {
      std::ostringstream why;
      why << "sent no HIL_ACTUATOR_CONTROLS within " << timeouts_.reply_s << " s of wall time";
      lost(why.str());
    }
    if (seconds_since(*connected_) >= timeouts_.connect_s) {
      std::ostringstream why;
      why << "connected but sent no HIL_ACTUATOR_CONTROLS within " << timeouts_.connect_s << " s of wall time";
      lost(why.str());
    }
    return std::nullopt;
  } catch (const WaitInterrupted& e) {
    throw ControllerLost(std::string(e.what()) + " while waiting for px4 on TCP " + to_string(listen_at_));
  }
}

}  // namespace quadsim
