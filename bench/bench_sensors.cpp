// Sensor cost (Release build), one run printing every figure beside the tick they sit in:
//   each sensor alone, per sample, noise on: the IMU of each part, the barometer, the
//   magnetometer, a GPS fix (WGS-84 conversion included);
//   every sensor of assets/scenarios/bench/full_tick.yaml at its default rate, per tick
//   (sense(), the rangefinder's ray through Bullet included);
//   the full tick of that scenario (bench_engine's (b0)).
// The ratio of the last two is the sensors' share of a tick.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "quadsim/engine/input.hpp"
#include "quadsim/engine/sensors.hpp"
#include "quadsim/scenario/config/scenario.hpp"

namespace {

using namespace quadsim;

class NoRays final : public RayCaster {
 public:
  std::optional<double> cast_ray_m(const Eigen::Vector3d&, const Eigen::Vector3d&) const override { return {}; }
};

enum class Only { imu, barometer, magnetometer, gps };

// A config whose one sensor samples every tick at 1 kHz, the others once a second.
SensorsConfig only(Only sensor, ImuPart part) {
  SensorsConfig s;
  s.noise = true;
  s.imu = imu_part(part);
  s.truth.rate_hz = s.pose.rate_hz = s.rangefinder.rate_hz = 1.0;
  s.imu.rate_hz = sensor == Only::imu ? 1000.0 : 1.0;
  s.barometer.rate_hz = sensor == Only::barometer ? 1000.0 : 1.0;
  s.magnetometer.rate_hz = sensor == Only::magnetometer ? 1000.0 : 1.0;
  s.gps.rate_hz = sensor == Only::gps ? 1000.0 : 1.0;
  s.gps.latency_s = 0.0;
  return s;
}

void BM_Sensor(benchmark::State& state, Only sensor, ImuPart part) {
  SimConfig c;
  c.backend = Backend::analytical;
  c.vehicles.front().sensors = only(sensor, part);
  c.vehicles.front().initial.state.p_W = {1.0, 2.0, 10.0};
  const SimModel model = make_model(c);
  SensorState sensor_state(c.vehicles.front().sensors, c.seed, 0);
  SensorReadings readings;
  RigidBodyState s = c.vehicles.front().initial.state;
  s.q_WB = quaternion_from_euler({0.1, -0.05, 0.3});
  std::int64_t tick = 1;  // never 0: the once-a-second sensors stay quiet but for every 1000th
  for (auto _ : state) {
    const SensorInput in{tick, static_cast<double>(tick) * model.dt_s, &s, Eigen::Vector3d::Zero(),
                         c.world.g_W_m_s2, &model.config.site};
    sample_sensors(model.config.vehicles[0].sensors, model.vehicles[0].sensor_periods, in, NoRays(), sensor_state,
                   readings);
    ++tick;
  }
  benchmark::DoNotOptimize(readings);
}

Scenario full_tick() { return load_scenario(asset_path("scenarios/bench/full_tick.yaml")); }

// Every sensor of the scenario at its default rate: the tick's step 1 alone.
void BM_Sense(benchmark::State& state) {
  const Scenario scenario = full_tick();
  SimData data(*scenario.model);
  for (auto _ : state) {
    sense(*scenario.model, data);
    ++data.tick;  // the next tick's sensors, at the same state
  }
  benchmark::DoNotOptimize(data.sensors);
}

void BM_FullTick(benchmark::State& state) {
  const Scenario scenario = full_tick();
  const SimModel& model = *scenario.model;
  SimData data(model);
  std::vector<InputSource> inputs = make_inputs(scenario);
  for (auto _ : state) step(model, data, inputs);
  if (data.status.reason != StopReason::none) state.SkipWithError(data.status.detail.c_str());
}

BENCHMARK_CAPTURE(BM_Sensor, imu_adis16448, Only::imu, ImuPart::adis16448)->Name("imu_adis16448");
BENCHMARK_CAPTURE(BM_Sensor, imu_icm42688p, Only::imu, ImuPart::icm42688p)->Name("imu_icm42688p");
BENCHMARK_CAPTURE(BM_Sensor, barometer, Only::barometer, ImuPart::adis16448)->Name("barometer");
BENCHMARK_CAPTURE(BM_Sensor, magnetometer, Only::magnetometer, ImuPart::adis16448)->Name("magnetometer");
BENCHMARK_CAPTURE(BM_Sensor, gps, Only::gps, ImuPart::adis16448)->Name("gps_fix");
BENCHMARK(BM_Sense)->Name("sense_default_rates");
BENCHMARK(BM_FullTick)->Name("full_tick")->MinTime(1.0);

}  // namespace

int main(int argc, char** argv) {
  bench::SummaryReporter reporter;
  if (!bench::run_benchmarks(argc, argv, reporter)) return 2;
  const double tick = reporter.ns("full_tick");
  std::printf("\nCPU time per sample (one sensor at 1 kHz), and per tick:\n");
  for (const char* name : {"imu_adis16448", "imu_icm42688p", "barometer", "magnetometer", "gps_fix",
                           "sense_default_rates", "full_tick"}) {
    const double ns = reporter.ns(name);
    if (ns <= 0.0) continue;
    std::printf("%-22s %8.1f ns", name, ns);
    if (tick > 0.0) std::printf("   %5.1f %% of the full tick", 100.0 * ns / tick);
    std::printf("\n");
  }
  benchmark::Shutdown();
  return 0;
}
