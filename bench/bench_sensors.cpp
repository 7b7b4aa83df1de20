// Sensor cost (Release build), one run printing every figure beside the tick they sit in:
//   each sensor alone, per sample, noise on: the IMU of each part, the barometer, the
//   magnetometer, a GPS fix (WGS-84 conversion included);
//   every sensor of assets/scenarios/bench/full_tick.yaml at its default rate, per tick
//   (sense(), the rangefinder's ray through Bullet included);
//   the full tick of that scenario (bench_engine's (b0)).
//   the EKF's steps (estimation/ekf.hpp): an IMU integration, a covariance step, a GPS,
//   barometer and magnetometer update;
//   the figure-eight on the EKF (assets/scenarios/stack/figure_eight_ekf.yaml): sense()
//   with the filter, per tick, and its full tick.
// The ratio of sense() to the full tick is the sensors' (and the filter's) share of it.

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

constexpr const char* kFullTick = "scenarios/bench/full_tick.yaml";
constexpr const char* kFigureEight = "scenarios/stack/figure_eight_ekf.yaml";

// The scenario's first second flown, so that a filter's covariance is a flying one's.
void fly_first_second(const Scenario& scenario, SimData& data) {
  std::vector<InputSource> inputs = make_inputs(scenario);
  while (data.t_s < 1.0) step(*scenario.model, data, inputs);
}

EkfState flying_filter() {
  const Scenario scenario = load_scenario(asset_path(kFigureEight));
  SimData data(*scenario.model);
  fly_first_second(scenario, data);
  return data.estimate[0].ekf;
}

enum class EkfStep { integrate, covariance, gps, baro, mag };

void BM_Ekf(benchmark::State& state, EkfStep which) {
  const EkfState start = flying_filter();
  EkfNoise noise;
  noise.gyro_noise_density_rad_s_rthz = 1.87e-4;
  noise.accel_noise_density_m_s2_rthz = 1.86e-3;
  noise.gps_horizontal_noise_m = noise.gps_vertical_noise_m = 0.5;
  noise.gps_velocity_noise_m_s = 0.05;
  noise.baro_noise_m = 0.1;
  noise.mag_noise_uT = 0.3;
  const EstimatorConfig config;
  const Eigen::Vector3d g_W(0.0, 0.0, -9.81), B_W(2.0, 21.0, -43.0);
  EkfState s = start;
  for (auto _ : state) {
    switch (which) {
      case EkfStep::integrate: ekf_integrate_imu(s, {0.01, -0.02, 0.1}, {0.1, 0.2, 9.8}, g_W, 1e-3); break;
      case EkfStep::covariance: ekf_propagate_covariance(s, noise, 1e-2); break;
      case EkfStep::gps: ekf_update_gps(s, noise, config, s.p_W, s.v_W, s.p_W, s.v_W); break;
      case EkfStep::baro: ekf_update_baro(s, noise, config, s.p_W.z()); break;
      case EkfStep::mag: ekf_update_mag(s, noise, config, s.q_WB.conjugate() * B_W, B_W); break;
    }
    benchmark::DoNotOptimize(s.P);
    if (which != EkfStep::integrate && which != EkfStep::covariance) s = start;  // keep P a flying one's
  }
}

// A scenario's sense() per tick after its first second: every sensor at its rate, the
// filter's steps where it runs.
void BM_Sense(benchmark::State& state, const char* file) {
  const Scenario scenario = load_scenario(asset_path(file));
  SimData data(*scenario.model);
  fly_first_second(scenario, data);
  for (auto _ : state) {
    sense(*scenario.model, data);
    ++data.tick;  // the next tick's sensors, at the same state
    data.t_s = static_cast<double>(data.tick) * scenario.model->dt_s;
  }
  benchmark::DoNotOptimize(data.sensors);
  benchmark::DoNotOptimize(data.estimate);
}

// A scenario's whole tick, started again at its duration.
void BM_FullTick(benchmark::State& state, const char* file) {
  const Scenario scenario = load_scenario(asset_path(file));
  SimData data(*scenario.model);
  std::vector<InputSource> inputs = make_inputs(scenario);
  for (auto _ : state) {
    step(*scenario.model, data, inputs);
    if (data.t_s >= scenario.duration_s) reset(*scenario.model, data);
  }
  if (data.status.reason != StopReason::none) state.SkipWithError(data.status.detail.c_str());
}

BENCHMARK_CAPTURE(BM_Sensor, imu_adis16448, Only::imu, ImuPart::adis16448)->Name("imu_adis16448");
BENCHMARK_CAPTURE(BM_Sensor, imu_icm42688p, Only::imu, ImuPart::icm42688p)->Name("imu_icm42688p");
BENCHMARK_CAPTURE(BM_Sensor, barometer, Only::barometer, ImuPart::adis16448)->Name("barometer");
BENCHMARK_CAPTURE(BM_Sensor, magnetometer, Only::magnetometer, ImuPart::adis16448)->Name("magnetometer");
BENCHMARK_CAPTURE(BM_Sensor, gps, Only::gps, ImuPart::adis16448)->Name("gps_fix");
BENCHMARK_CAPTURE(BM_Sense, default_rates, kFullTick)->Name("sense_default_rates");
BENCHMARK_CAPTURE(BM_FullTick, default_rates, kFullTick)->Name("full_tick")->MinTime(1.0);
BENCHMARK_CAPTURE(BM_Ekf, integrate, EkfStep::integrate)->Name("ekf_imu_integration");
BENCHMARK_CAPTURE(BM_Ekf, covariance, EkfStep::covariance)->Name("ekf_covariance_step");
BENCHMARK_CAPTURE(BM_Ekf, gps, EkfStep::gps)->Name("ekf_gps_update");
BENCHMARK_CAPTURE(BM_Ekf, baro, EkfStep::baro)->Name("ekf_baro_update");
BENCHMARK_CAPTURE(BM_Ekf, mag, EkfStep::mag)->Name("ekf_mag_update");
BENCHMARK_CAPTURE(BM_Sense, figure_eight, kFigureEight)->Name("sense_figure_eight_ekf");
BENCHMARK_CAPTURE(BM_FullTick, figure_eight, kFigureEight)->Name("full_tick_figure_eight_ekf")->MinTime(1.0);

}  // namespace

int main(int argc, char** argv) {
  bench::SummaryReporter reporter;
  if (!bench::run_benchmarks(argc, argv, reporter)) return 2;
  const double tick = reporter.ns("full_tick");
  const double ekf_tick = reporter.ns("full_tick_figure_eight_ekf"), ekf_sense = reporter.ns("sense_figure_eight_ekf");
  std::printf("\nCPU time per sample (one sensor at 1 kHz), and per tick:\n");
  for (const char* name : {"imu_adis16448", "imu_icm42688p", "barometer", "magnetometer", "gps_fix",
                           "sense_default_rates", "full_tick", "ekf_imu_integration", "ekf_covariance_step",
                           "ekf_gps_update", "ekf_baro_update", "ekf_mag_update", "sense_figure_eight_ekf",
                           "full_tick_figure_eight_ekf"}) {
    const double ns = reporter.ns(name);
    if (ns <= 0.0) continue;
    std::printf("%-22s %8.1f ns", name, ns);
    if (tick > 0.0) std::printf("   %5.1f %% of the full tick", 100.0 * ns / tick);
    std::printf("\n");
  }
  if (ekf_tick > 0.0 && ekf_sense > 0.0) {
    std::printf("figure-eight on the EKF: sense() with the filter is %.1f %% of its own full tick\n",
                100.0 * ekf_sense / ekf_tick);
  }
  benchmark::Shutdown();
  return 0;
}
