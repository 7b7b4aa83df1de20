// The SITL bridge's own cost (Release build), beside the physics tick, in one run:
//   the codecs: the sensors into Betaflight's fdm_packet and its servo_packet decoded;
//   the sensors into ArduPilot's JSON line and its servo packet decoded;
//   the sensors into PX4's MAVLink 2 frames (HIL_SENSOR, HIL_STATE_QUATERNION, RC_CHANNELS)
//   and a HIL_ACTUATOR_CONTROLS frame read back from a stream;
//   one lockstep exchange for each, over loopback UDP (Betaflight, ArduPilot) and TCP
//   (PX4): the RC and the state out, the motors back, against a peer thread that answers
//   at once: the bridge's round trip with a firmware that takes no time, wall time;
//   the full tick of assets/scenarios/bench/full_tick.yaml (bench_engine's (b0)).
// A real firmware adds its own time to the exchange (docs/sitl.md gives Betaflight's).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <functional>
#include <cstdio>
#include <thread>
#include <vector>

#include "bench_support.hpp"
#include "quadsim/engine/input.hpp"
#include "quadsim/scenario/config/scenario.hpp"
#include "quadsim/sitl/link.hpp"
#include "quadsim/world/assets.hpp"

namespace {

using namespace quadsim;

SensorReadings flying() {
  SensorReadings s;
  s.imu.gyro_B_rad_s = {0.01, -0.02, 0.1};
  s.imu.accel_B_m_s2 = {0.1, 0.2, 9.8};
  s.truth.state.q_WB = quaternion_from_euler({0.1, -0.05, 0.3});
  s.gps.fix = GpsFix::fix_3d;
  s.gps.latitude_deg = 47.4, s.gps.longitude_deg = 8.5;
  s.baro.altitude_m = 410.0, s.baro.pressure_Pa = 96500.0;
  return s;
}

void BM_Codec(benchmark::State& state) {
  const SensorReadings s = flying();
  GpsMirror mirror;
  const std::array<std::uint8_t, kBetaflightMotorBytes> servo{0, 0, 128, 62, 0, 0, 0, 63, 0, 0, 64, 63, 0, 0, 128, 63};
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(encode_fdm(betaflight_fdm(t, s, mirror)));
    benchmark::DoNotOptimize(decode_motors(servo, servo.size()));
    t += 1e-3;
  }
}

void BM_ArduPilotCodec(benchmark::State& state) {
  const SensorReadings s = flying();
  std::array<std::uint8_t, 40> servo{0x1a, 0x48, 0xe8, 0x03};
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(encode_state(ardupilot_state(t, s)));
    benchmark::DoNotOptimize(decode_servo(servo, servo.size()));
    t += 1e-3;
  }
}

void BM_Px4Codec(benchmark::State& state) {
  const SensorReadings s = flying();
  const Geodetic origin = site_origin(SiteParams{});
  Px4LinkParams p;
  p.rc_us.rows = {{0, 1500, 1500, 1000, 1500, 2000, 1000, 1000, 1000}};
  const std::vector<std::uint8_t> act = encode_frame({0, 1, 1, 93, std::vector<std::uint8_t>(81, 0x3f)});
  MavlinkReader reader;
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(encode_frame({0, 1, 51, 107, payload(px4_hil_sensor(t, s, true, true))}));
    benchmark::DoNotOptimize(encode_frame({0, 1, 51, 115, payload(px4_hil_state(t, s, origin))}));
    reader.feed(act);
    benchmark::DoNotOptimize(decode_hil_actuator_controls(reader.next()->payload));
    t += 4e-3;
  }
}

// A firmware in a thread of its own that answers at once: `step` (one wait, and the
// answer) runs until the benchmark ends.
class EchoPeer {
 public:
  EchoPeer(const Endpoint& local, std::function<void(const UdpSocket&)> step)
      : socket_(local), thread_([this, step] {
          while (!stop_) step(socket_);
        }) {}
  ~EchoPeer() {
    stop_ = true;
    thread_.join();
  }

 private:
  UdpSocket socket_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// Betaflight: a servo_packet for each fdm_packet.
EchoPeer betaflight_peer(std::int64_t state_port, std::int64_t motor_port) {
  return EchoPeer({"127.0.0.1", state_port}, [motor_port](const UdpSocket& socket) {
    std::array<std::uint8_t, 256> in{};
    const std::array<std::uint8_t, kBetaflightMotorBytes> servo{};
    if (socket.receive(in, 0.05).value_or(Datagram{}).length == kBetaflightFdmBytes) {
      socket.send_to({"127.0.0.1", motor_port}, servo);
    }
  });
}

// ArduPilot: its next frame as soon as a state line arrives (the same one again after 50 ms).
EchoPeer ardupilot_peer(std::int64_t physics_port) {
  return EchoPeer({"127.0.0.1", 0}, [physics_port, frame = std::uint32_t{0}](const UdpSocket& socket) mutable {
    std::array<std::uint8_t, 1024> in{};
    std::array<std::uint8_t, 40> servo{0x1a, 0x48, 0xe8, 0x03};
    std::memcpy(servo.data() + 4, &frame, 4);
    socket.send_to({"127.0.0.1", physics_port}, servo);
    if (socket.receive(in, 0.05)) ++frame;
  });
}

// PX4: a HIL_ACTUATOR_CONTROLS for each HIL_SENSOR, over the TCP connection it opens.
class Px4Peer {
 public:
  explicit Px4Peer(std::int64_t port) : thread_([this, port] { serve(port); }) {}
  ~Px4Peer() {
    stop_ = true;
    thread_.join();
  }

 private:
  void serve(std::int64_t port) {
    const std::optional<TcpStream> connected = TcpStream::connect({"127.0.0.1", port}, 5.0);
    if (!connected) return;
    const TcpStream& stream = *connected;
    MavlinkReader reader;
    std::array<std::uint8_t, 4096> in{};
    std::vector<std::uint8_t> controls(81, 0);
    while (!stop_) {
      const std::optional<std::size_t> n = stream.receive(in, 0.05);
      if (n && *n == 0) return;
      if (n) reader.feed(std::span(in).first(*n));
      while (const auto frame = reader.next()) {
        if (frame->message_id != 107) continue;
        std::copy_n(frame->payload.begin(), 8, controls.begin());  // the sample's time_usec
        stream.send(encode_frame({0, 1, 1, 93, controls}));
      }
    }
  }
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// Exchanges at 1 kHz of simulated time, each answered by the peer.
template <class Link>
void exchange_every_tick(benchmark::State& state, Link& link) {
  const SensorReadings s = flying();
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(link.exchange(t, s));
    t += 1e-3;
  }
  for (const auto& [name, n] : link.counters()) {
    if ((name == "resends" || name == "stale") && n > 0) state.SkipWithError("the echo peer missed an exchange");
  }
}

void BM_ArduPilotExchange(benchmark::State& state) {
  ArduPilotLinkParams p;
  p.physics_port = 19511, p.rc_port = 19512;
  p.rc_us.rows = {{0, 1500, 1500, 1000, 1500, 2000, 1000, 1000, 1000}};
  ArduPilotLink link(p, {});
  const EchoPeer peer = ardupilot_peer(p.physics_port);
  exchange_every_tick(state, link);
}

void BM_Px4Exchange(benchmark::State& state) {
  Px4LinkParams p;
  p.port = 19521;
  p.rc_us.rows = {{0, 1500, 1500, 1000, 1500, 2000, 1000, 1000, 1000}};
  Px4Link link(p, {}, 1.0, site_origin(SiteParams{}));
  const Px4Peer peer(p.port);
  exchange_every_tick(state, link);
}

void BM_Exchange(benchmark::State& state) {
  BetaflightLinkParams p;
  p.state_port = p.rc_port = 19501;
  p.motor_port = 19502;
  p.rc_us.rows = {{0, 1500, 1500, 1000, 1500, 2000, 1000, 1000, 1000}};
  const EchoPeer peer = betaflight_peer(p.state_port, p.motor_port);
  BetaflightLink link(p, {});
  exchange_every_tick(state, link);
}

void BM_FullTick(benchmark::State& state) {
  const Scenario scenario = load_scenario(asset_path("scenarios/bench/full_tick.yaml"));
  SimData data(*scenario.model);
  std::vector<InputSource> inputs = make_inputs(scenario);
  for (auto _ : state) {
    step(*scenario.model, data, inputs);
    if (data.t_s >= scenario.duration_s) reset(*scenario.model, data);
  }
}

BENCHMARK(BM_Codec)->Name("betaflight_codec");
BENCHMARK(BM_Exchange)->Name("betaflight_exchange_udp")->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_ArduPilotCodec)->Name("ardupilot_codec");
BENCHMARK(BM_ArduPilotExchange)->Name("ardupilot_exchange_udp")->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_Px4Codec)->Name("px4_codec");
BENCHMARK(BM_Px4Exchange)->Name("px4_exchange_tcp")->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_FullTick)->Name("full_tick")->UseRealTime()->MinTime(1.0);

}  // namespace

int main(int argc, char** argv) {
  bench::SummaryReporter reporter;
  if (!bench::run_benchmarks(argc, argv, reporter)) return 2;
  const double tick = reporter.wall_ns("full_tick"), exchange = reporter.wall_ns("betaflight_exchange_udp");
  const double codec = reporter.wall_ns("betaflight_codec");
  std::printf("\nWall time, one run:\n");
  std::printf("betaflight codec (sensors to fdm_packet, servo_packet decoded)  %9.1f ns\n", codec);
  std::printf("betaflight exchange over loopback UDP, peer answering at once   %9.1f ns\n", exchange);
  std::printf("ardupilot codec (sensors to the JSON line, servo packet decoded) %9.1f ns\n",
              reporter.wall_ns("ardupilot_codec"));
  std::printf("ardupilot exchange over loopback UDP, peer answering at once    %9.1f ns\n",
              reporter.wall_ns("ardupilot_exchange_udp"));
  std::printf("px4 codec (HIL_SENSOR and HIL_STATE_QUATERNION framed, controls read) %9.1f ns\n",
              reporter.wall_ns("px4_codec"));
  std::printf("px4 exchange over loopback TCP, peer answering at once          %9.1f ns\n",
              reporter.wall_ns("px4_exchange_tcp"));
  std::printf("physics tick (bench/full_tick.yaml)                             %9.1f ns\n", tick);
  if (tick > 0.0 && exchange > 0.0) {
    std::printf("an exchange costs %.1f physics ticks; exchanging every tick caps a run at %.0fx real time (1 kHz)\n",
                exchange / tick, 1e6 / (exchange + tick));
  }
  benchmark::Shutdown();
  return 0;
}
