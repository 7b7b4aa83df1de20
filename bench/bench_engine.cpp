// Engine throughput, one run printing every figure (Release build):
//   (a) bare Bullet: one rigid body (the vehicle's compound of hulls) over the same
//       ground and collision configuration, 1 kHz, a constant force applied in the
//       pre-tick callback;
//   (b) the full tick: Bullet, force model, motors, every sensor with noise on at its
//       default rate, the measurement assembler, the PD controller and the mixer each
//       tick, a 100 Hz log (assets/scenarios/bench/full_tick.yaml);
//   (c) (b) with 100 static obstacles.
// Targets: (b)/(a) <= 1.3 and (b) >= 1e6 ticks/s.
//
// (a) steps Bullet directly: it is the baseline the engine's own overhead is measured
// against, so it must not go through the engine's tick. It builds its shapes and world
// settings with the backend's own functions (engine/bullet_shapes.hpp), so that it
// cannot drift from the engine's collision configuration.

#include <benchmark/benchmark.h>
#include <btBulletDynamicsCommon.h>

#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/bullet_shapes.hpp"
#include "engine/mesh.hpp"
#include "engine/scenario.hpp"
#include "engine/sim.hpp"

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
  const std::unique_ptr<GroundShape> ground_shape = make_ground_shape(world_desc.ground, *shape.compound);
  btRigidBody ground(btRigidBody::btRigidBodyConstructionInfo(0.0, nullptr, ground_shape.get()));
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
std::vector<Obstacle> obstacle_field() {
  std::vector<Obstacle> out;
  for (int i = 0; i < 100; ++i) {
    Obstacle o;
    o.name = "obstacle_" + std::to_string(i);
    o.p_W_m = {3.0 * (i % 10) - 13.5, 3.0 * (i / 10) - 13.5, 0.5};
    switch (i % 4) {
      case 0:
        o.shape = BoxShape{};
        break;
      case 1:
        o.shape = SphereShape{};
        break;
      case 2:
        o.shape = CylinderShape{};
        break;
      default:
        o.shape = CapsuleShape{};
        break;
    }
    out.push_back(o);
  }
  return out;
}

// (b) and (c) fly the scenario file assets/scenarios/bench/full_tick.yaml: the PD every
// tick on noisy sensors, a 100 Hz log; (c) adds the obstacle field.
void BM_FullTick(benchmark::State& state) {
  Scenario scenario = load_scenario(asset_path("scenarios/bench/full_tick.yaml"));
  if (state.range(0) > 0) scenario.sim.world.obstacles = obstacle_field();
  const SimModel model = make_model(scenario.sim);
  SimData data(model);
  InputSource input = make_input_source(scenario);
  for (auto _ : state) step(model, data, input);
  benchmark::DoNotOptimize(data.state);
  if (data.status.reason != StopReason::none) state.SkipWithError(data.status.detail.c_str());
  state.counters["ticks/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_BareBullet)->Name("a_bare_bullet")->MinTime(1.0);
BENCHMARK(BM_FullTick)->Name("b_full_tick")->Arg(0)->MinTime(1.0);
BENCHMARK(BM_FullTick)->Name("c_full_tick_100_obstacles")->Arg(100)->MinTime(1.0);

// Keeps each benchmark's CPU time per tick (the median with --benchmark_repetitions)
// for the summary. CPU time, because the machine is shared: wall time counts waiting.
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name != "median") continue;
      ns_per_tick[run.run_name.function_name] = run.GetAdjustedCPUTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> ns_per_tick;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto get = [&](const std::string& name) {
    const auto it = reporter.ns_per_tick.find(name);
    return it == reporter.ns_per_tick.end() ? 0.0 : it->second;
  };
  const double a = get("a_bare_bullet"), b = get("b_full_tick"), c = get("c_full_tick_100_obstacles");
  if (a > 0.0 && b > 0.0) {
    std::printf("\nCPU time per tick:\n(a) bare Bullet            %8.1f ns/tick  %10.0f ticks/s\n", a, 1e9 / a);
    std::printf("(b) full tick              %8.1f ns/tick  %10.0f ticks/s  (target >= 1e6)\n", b, 1e9 / b);
    if (c > 0.0) std::printf("(c) full tick, 100 obst.   %8.1f ns/tick  %10.0f ticks/s\n", c, 1e9 / c);
    std::printf("(b)/(a) = %.3f  (target <= 1.3)\n", b / a);
  }
  benchmark::Shutdown();
  return 0;
}
