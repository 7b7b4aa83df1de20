// Engine throughput, one run printing every figure (Release build):
//   (a) bare Bullet: one rigid body (the vehicle's compound of hulls) over the same
//       ground and collision configuration, 1 kHz, a constant force applied in the
//       pre-tick callback;
//   (b) the full tick: Bullet, force model, motors, every sensor with noise on at its
//       default rate, the measurement, the PD controller and the mixer each tick
//       (assets/scenarios/bench/full_tick.yaml), with a 100 Hz recorder attached;
//   (b0) the same tick with no observer;
//   (c) (b) with 100 static obstacles;
//   (d) (b) with the full propulsion model (docs/propulsion.md): a polynomial propeller
//       with the inflow, spin-down lag, the electric motors and a battery with its RC
//       pair, drawn every tick;
//   (e) (b) with six faults, five of them active (docs/faults.md).
// Targets: (b) >= 1.1e6 ticks/s; (d)/(b) <= 1.10. (b)/(a), (b)/(b0) and (d)/(b) are printed.
//
// (a) steps Bullet directly: it is the baseline the engine's own overhead is measured
// against, so it must not go through the engine's tick. It builds its shapes and world
// settings with the backend's own functions (engine/detail/bullet_shapes.hpp), so that it
// cannot drift from the engine's collision configuration.

#include <benchmark/benchmark.h>
#include <btBulletDynamicsCommon.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "quadsim/engine/detail/bullet_shapes.hpp"
#include "bench_support.hpp"
#include "quadsim/engine/input.hpp"
#include "quadsim/engine/recorder.hpp"
#include "quadsim/scenario/config/scenario.hpp"
#include "quadsim/world/mesh.hpp"

namespace {

using namespace quadsim;

constexpr double kDt_s = 1e-3;
constexpr double kHoverAltitude_m = 10.0;

void BM_BareBullet(benchmark::State& state) {
  const AirframeParams a = luukkonen2011();
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  const WorldDesc world_desc;  // the engine's defaults: gravity, ground
  configure_world(world, to_bt(world_desc.g_W_m_s2));

  const VehicleDesc vehicle;
  const VehicleShape shape = make_vehicle_shape(load_mesh(vehicle.mesh_file, static_cast<float>(vehicle.mesh_scale)),
                                                vehicle.collision_margin_m);
  GroundShape ground_shape(world_desc.ground, ground_reach_m(*shape.compound));
  btRigidBody ground(btRigidBody::btRigidBodyConstructionInfo(0.0, nullptr, &ground_shape));
  world.addRigidBody(&ground);

  const Eigen::Vector3d& I = a.inertia_kg_m2;
  btRigidBody::btRigidBodyConstructionInfo info(a.mass_kg, nullptr, shape.compound.get(),
                                                btVector3(I.x(), I.y(), I.z()));
  info.m_startWorldTransform.setOrigin(btVector3(0, 0, kHoverAltitude_m));
  btRigidBody body(info);
  body.setActivationState(DISABLE_DEACTIVATION);
  world.addRigidBody(&body);

  struct Push {
    btRigidBody* body;
    btVector3 force_N;
  } push{&body, btVector3(0, 0, -a.mass_kg * world_desc.g_W_m_s2.z())};
  world.setInternalTickCallback(
      [](btDynamicsWorld* w, btScalar) {
        auto* p = static_cast<Push*>(w->getWorldUserInfo());
        p->body->clearForces();
        p->body->applyGravity();
        p->body->applyCentralForce(p->force_N);
      },
      &push, true);

  for (auto _ : state) world.stepSimulation(kDt_s, 0, kDt_s);
  benchmark::DoNotOptimize(body.getCenterOfMassTransform());
  state.counters["ticks/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  world.removeRigidBody(&body);
  world.removeRigidBody(&ground);
}

// 100 static obstacles of every primitive kind on a 10 x 10 grid, clear of the vehicle.
std::vector<Override> obstacle_field() {
  const char* shapes[] = {"box", "sphere", "cylinder", "capsule"};
  std::string list = "[";
  for (int i = 0; i < 100; ++i) {
    list += (i ? ", " : "") + std::string("{name: obstacle_") + std::to_string(i) + ", shape: " + shapes[i % 4] +
            ", p_W_m: [" + std::to_string(3.0 * (i % 10) - 13.5) + ", " + std::to_string(3.0 * (i / 10) - 13.5) +
            ", 0.5]}";
  }
  return {{"world.obstacles", list + "]", "bench_engine (c)"}};
}

// (d)'s airframe: every propulsion part on, on the default airframe with a 4S pack (hover
// needs u = 0.40). The PD on noisy sensors spins the paper's heavy rotors (I_m = 3.4e-5
// kg m^2) up and down by thousands of rad/s^2, which draws kilowatt peaks: a 3S pack
// of 30 mOhm would be spent within a second. The capacity is 10^7 mAh so that the
// benchmark's millions of ticks (an hour of flight) do not drain it.
std::vector<Override> full_propulsion() {
  const char* source = "bench_engine (d)";
  return {{"airframe.thrust_linear_coeff_N_s", "1e-5", source},
          {"airframe.thrust_offset_N", "-0.01", source},
          {"airframe.zero_thrust_advance_ratio", "0.6", source},
          {"airframe.motor.time_constant_down_s", "0.03", source},
          {"airframe.motor.electric", "{kv_rad_s_V: 100, resistance_Ohm: 0.1, no_load_current_A: 0.5}", source},
          {"airframe.battery", "{cells: 4, capacity_mAh: 1e7, resistance_Ohm: 0.01, rc_resistance_Ohm: 0.01, rc_capacitance_F: 1000}", source}};
}

// (e)'s faults, active from the start on the models they touch (docs/faults.md): a
// propeller at 95 % of its thrust, an IMU bias step and vibration, a GPS drift and a
// barometer drift, and one that never begins (its altitude is never reached) but is
// checked every tick.
std::vector<Override> active_faults() {
  return {{"faults",
           "[{kind: rotor_thrust_loss, rotor: 1, fraction: 0.05}, {kind: imu_bias_step, gyro_B_rad_s: [0.001, 0, 0]},"
           " {kind: imu_vibration, accel_amplitude_B_m_s2: [0, 0, 0.5]}, {kind: gps_drift, rate_W_m_s: [0.001, 0, 0]},"
           " {kind: baro_drift, rate_Pa_s: 0.01}, {kind: rotor_stop, rotor: 2, min_altitude_m: 1000}]",
           "bench_engine (e)"}};
}

enum class Logging { none, recorder_100_hz };

// (b), (b0) and (c) fly the scenario file assets/scenarios/bench/full_tick.yaml: the PD
// every tick on noisy sensors; (c) adds the obstacle field.
void BM_FullTick(benchmark::State& state, Logging logging, std::vector<Override> overrides) {
  const Scenario scenario = load_scenario(asset_path("scenarios/bench/full_tick.yaml"), {std::move(overrides)});
  const SimModel& model = *scenario.model;
  SimData data(model);
  std::vector<InputSource> inputs = make_inputs(scenario);
  bench::NullSink sink;
  Recorder recorder(scenario.telemetry_decimation, {&sink});
  if (logging == Logging::recorder_100_hz) attach(model, data, recorder);
  for (auto _ : state) step(model, data, inputs);
  benchmark::DoNotOptimize(data.state);
  if (data.status.reason != StopReason::none) state.SkipWithError(data.status.detail.c_str());
  state.counters["ticks/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_BareBullet)->Name("a_bare_bullet")->MinTime(1.0);
BENCHMARK_CAPTURE(BM_FullTick, recorder, Logging::recorder_100_hz, {})->Name("b_full_tick_recorder")->MinTime(1.0);
BENCHMARK_CAPTURE(BM_FullTick, none, Logging::none, {})->Name("b0_full_tick_no_observer")->MinTime(1.0);
BENCHMARK_CAPTURE(BM_FullTick, obstacles, Logging::recorder_100_hz, obstacle_field())
    ->Name("c_full_tick_100_obstacles")
    ->MinTime(1.0);
BENCHMARK_CAPTURE(BM_FullTick, propulsion, Logging::recorder_100_hz, full_propulsion())
    ->Name("d_full_tick_full_propulsion")
    ->MinTime(1.0);
BENCHMARK_CAPTURE(BM_FullTick, faults, Logging::recorder_100_hz, active_faults())
    ->Name("e_full_tick_six_faults")
    ->MinTime(1.0);

}  // namespace

int main(int argc, char** argv) {
  bench::SummaryReporter reporter;
  if (!bench::run_benchmarks(argc, argv, reporter)) return 2;
  const auto get = [&](const std::string& name) { return reporter.ns(name); };
  const double a = get("a_bare_bullet"), b = get("b_full_tick_recorder"), b0 = get("b0_full_tick_no_observer"),
               c = get("c_full_tick_100_obstacles"), d = get("d_full_tick_full_propulsion"),
               e = get("e_full_tick_six_faults");
  const auto line = [](const char* label, double ns, const char* note) {
    if (ns > 0.0) std::printf("%-34s %8.1f ns/tick  %10.0f ticks/s  %s\n", label, ns, 1e9 / ns, note);
  };
  std::printf("\nCPU time per tick:\n");
  line("(a)  bare Bullet", a, "");
  line("(b)  full tick, 100 Hz recorder", b, "(target >= 1.1e6)");
  line("(b0) full tick, no observer", b0, "");
  line("(c)  (b) with 100 obstacles", c, "");
  line("(d)  (b) with the full propulsion", d, "");
  line("(e)  (b) with six faults", e, "");
  if (a > 0.0 && b > 0.0) std::printf("(b)/(a) = %.3f\n", b / a);
  if (b0 > 0.0 && b > 0.0) std::printf("(b)/(b0) = %.3f  (the recorder's share)\n", b / b0);
  if (d > 0.0 && b > 0.0) std::printf("(d)/(b) = %.3f  (the full propulsion's share; goal <= 1.10)\n", d / b);
  if (e > 0.0 && b > 0.0) std::printf("(e)/(b) = %.3f  (six faults' share)\n", e / b);
  benchmark::Shutdown();
  return 0;
}
