// The wind and the ground effect through the tick, on both backends: terminal velocity
// in a constant wind, a wind field sampled at the RK4 stages, reproducible turbulence,
// and the ground effect's height above whatever is below each rotor.

#include <gtest/gtest.h>

#include <cmath>

#include "engine_test_util.hpp"
#include "quadsim/models/ground_effect.hpp"

namespace quadsim {
namespace {

// Motors off, gravity off, far above the ground: only the drag acts, on v - w.
SimConfig drifting(Backend backend, const Eigen::Vector3d& v0_W) {
  SimConfig c = test::config_at({0.0, 0.0, 50.0}, backend);
  c.world.g_W_m_s2 = Eigen::Vector3d::Zero();
  test::vehicle(c).initial.state.v_W = v0_W;
  test::vehicle(c).initial.rotor_speeds_rad_s = RotorVector::Zero();
  return c;
}

// v(t) = w + (v0 - w) e^(-D t / m). The analytical backend's RK4 is within 1e-12; Bullet's
// semi-implicit Euler is the recursion v_k+1 = v_k - dt D / m (v_k - w) exactly, whose
// distance from the exponential is below k (dt D / m)^2 / 2 |v0 - w|.
TEST(Wind, TerminalVelocityIsTheClosedFormOnBothBackends) {
  const Eigen::Vector3d w_W(5.0, -2.0, 1.0), v0_W(0.0, 1.0, -1.0);
  for (Backend backend : {Backend::analytical, Backend::bullet}) {
    SimConfig c = drifting(backend, v0_W);
    c.wind.mean_W_m_s = w_W;
    const test::Run r = test::run_for(c, test::motors_off(), 3.0, 100);
    const double rate = test::vehicle(c).airframe.linear_drag_kg_s.x() / test::vehicle(c).airframe.mass_kg;
    const double dt = 1.0 / c.physics_rate_hz;
    for (const LogRow& row : r.log) {
      const double k = std::round(row.t_s / dt);
      const Eigen::Vector3d exact = w_W + (v0_W - w_W) * std::exp(-rate * row.t_s);
      const double error = (row.state.v_W - exact).norm();
      if (backend == Backend::analytical) {
        ASSERT_LT(error, 1e-12) << "t = " << row.t_s;
      } else {
        const Eigen::Vector3d euler = w_W + (v0_W - w_W) * std::pow(1.0 - dt * rate, k);
        ASSERT_LT((row.state.v_W - euler).norm(), 1e-12) << "t = " << row.t_s;
        ASSERT_LE(error, k * std::pow(dt * rate, 2) / 2.0 * (v0_W - w_W).norm() + 1e-12) << "t = " << row.t_s;
      }
    }
  }
}

// A wind rising linearly, w(t) = a t: m v' = -D (v - a t) has
// v(t) = a t - a m / D (1 - e^(-D t / m)) + v0 e^(-D t / m). Held over each tick, the wind
// would lag by dt / 2 (an error of a dt / 2); sampled at the stages, RK4 is exact to 1e-11.
TEST(Wind, AnalyticalBackendSamplesTheFieldAtItsStages) {
  SimConfig c = drifting(Backend::analytical, Eigen::Vector3d::Zero());
  const Eigen::Vector3d a_W(2.0, 0.0, -1.0);
  c.wind.table_W_m_s = {{0.0, Eigen::Vector3d::Zero()}, {10.0, 10.0 * a_W}};
  const test::Run r = test::run_for(c, test::motors_off(), 2.0, 50);
  const double rate = test::vehicle(c).airframe.linear_drag_kg_s.x() / test::vehicle(c).airframe.mass_kg;
  for (const LogRow& row : r.log) {
    const double t = row.t_s;
    const Eigen::Vector3d exact = a_W * t - a_W / rate * (1.0 - std::exp(-rate * t));
    ASSERT_LT((row.state.v_W - exact).norm(), 1e-11) << "t = " << t;
  }
  EXPECT_NEAR((r.data.wind_W_m_s[0] - a_W * (2.0 - 1e-3)).norm(), 0.0, 1e-12) << "the wind at the last tick's start";
}

SimConfig turbulent_hover(std::uint64_t seed) {
  SimConfig c = test::config_at({0.0, 0.0, 20.0});
  c.wind.turbulence.enabled = true;
  c.wind.turbulence.w20_m_s = w20_m_s(TurbulenceIntensity::moderate);
  c.wind.mean_W_m_s = {3.0, 0.0, 0.0};
  c.seed = seed;
  return c;
}

TEST(Wind, TurbulenceIsReproducibleBySeed) {
  SimConfig c = turbulent_hover(11);
  const test::Run a = test::run_for(c, test::hover_input(c), 2.0);
  const test::Run b = test::run_for(c, test::hover_input(c), 2.0);
  SimConfig other = turbulent_hover(12);
  const test::Run d = test::run_for(other, test::hover_input(other), 2.0);
  EXPECT_EQ(test::hash_log(a.log), test::hash_log(b.log)) << "same seed, same bytes";
  EXPECT_NE(test::hash_log(a.log), test::hash_log(d.log)) << "another seed, another flight";
  EXPECT_GT((a.log.back().state.p_W - d.log.back().state.p_W).norm(), 1e-3) << "m";
  // reset(seed) replays the same turbulence without a rebuild.
  SimModel model = make_model(c);
  SimData data(model);
  InputSource input = test::hover_input(c);
  run(model, data, std::span(&input, 1), {.duration_s = 2.0});
  const Eigen::Vector3d first = data.state[0].p_W;
  reset(model, data);
  run(model, data, std::span(&input, 1), {.duration_s = 2.0});
  EXPECT_EQ(data.state[0].p_W, first);
}

// Hovering at a fixed height with ideal motors commanded to the rotor speed that the
// Cheeseman-Bennett ratio at that height predicts for m g: the vertical force balances.
TEST(GroundEffect, SeesTheGroundOnBothBackendsAndThePlatformOnBullet) {
  for (Backend backend : {Backend::analytical, Backend::bullet}) {
    for (double z_over_R : {1.25, 2.0, 4.0}) {
      SimConfig c = test::config_at(Eigen::Vector3d::Zero(), backend);
      c.ground_effect.enabled = true;
      VehicleConfig& v = test::vehicle(c);
      v.airframe.motor.time_constant_s = 0.0;
      const double R = v.airframe.rotor_radius_m;
      v.initial.state.p_W.z() = z_over_R * R - v.airframe.rotor_height_m;
      const double ratio = ground_effect_ratio(c.ground_effect, R, z_over_R * R);
      const RotorVector w = RotorVector::Constant(test::hover_speed_rad_s(c) / std::sqrt(ratio));
      v.initial.rotor_speeds_rad_s = w;
      const test::Run r = test::run_for(c, RotorSpeedTable({{0.0, w}}), 0.05);
      EXPECT_NEAR(r.log.back().state.v_W.z(), 0.0, 1e-9) << "z/R = " << z_over_R;
      EXPECT_NEAR(r.data.air[0].held.thrust_ratio[0], ratio, 1e-12);
    }
  }
  // Over a platform 1 m high, the rotors see its top; beside it, the ground.
  SimConfig c = test::config_at({0.0, 0.0, 1.0 + 1.5 * 0.12 - 0.035});
  c.ground_effect.enabled = true;
  Obstacle platform;
  platform.name = "platform";
  platform.shape = BoxShape{{1.0, 1.0, 0.5}};
  platform.p_W_m = {0.0, 0.0, 0.5};
  c.world.obstacles.push_back(platform);
  const test::Run over = test::run_for(c, test::hover_input(c), 0.002);
  EXPECT_NEAR(over.data.air[0].held.thrust_ratio[0], ground_effect_ratio(c.ground_effect, 0.12, 1.5 * 0.12), 1e-6);
  c.world.obstacles.front().p_W_m.x() = 3.0;
  const test::Run beside = test::run_for(c, test::hover_input(c), 0.002);
  EXPECT_NEAR(beside.data.air[0].held.thrust_ratio[0], ground_effect_ratio(c.ground_effect, 0.12, 1.0 + 1.5 * 0.12), 1e-6);
}

}  // namespace
}  // namespace quadsim
