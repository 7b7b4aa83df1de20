// The tick as MuJoCo has it: commands as data, sense and act split, observers called only
// when due, reset without rebuilding the world, and open-loop tables that ideal motors
// follow exactly (checked against an independent adaptive integration).

#include <gtest/gtest.h>

#include <cmath>

#include "engine_test_util.hpp"
#include "quadsim/fields/config_error.hpp"
#include "quadsim/models/newton_euler.hpp"

namespace quadsim {
namespace {

// --- commands as data, split tick ---------------------------------------------------------------

TEST(Tick, WritingUBetweenSenseAndActIsTheClosedLoopWithoutCallbacks) {
  SimConfig c = test::config_at({0.0, 0.0, 2.0});
  c.control_rate_hz = 1000.0;
  test::vehicle(c).initial.state.q_WB = quaternion_from_euler({0.05, -0.02, 0.1});
  const AirframeParams& a = test::vehicle(c).airframe;
  // A proportional attitude and altitude hold, as a plain function of the measurement.
  const auto law = [&](const FlightMeasurement& m) {
    const Eigen::Vector3d tau = -a.inertia_kg_m2.cwiseProduct(36.0 * m.eta + 12.0 * m.w_B);
    return ControlInput(a.mass_kg * (9.81 + 2.0 * (2.0 - m.p_W.z())), tau.x(), tau.y(), tau.z());
  };
  InputSource loop = ClosedLoop{[](double) {
                                  return Reference{.p_W = {0.0, 0.0, 2.0}};
                                },
                                [&](const ControllerInput& in) { return ControllerOutput{.U = law(in.measurement)}; }};
  const auto with_callbacks = test::run_for(c, loop, 0.5);

  const SimModel m = make_model(c);
  SimData d(m);
  while (d.tick < 500) {
    sense(m, d);
    d.U[0] = law(measurement(m, d, 0));
    d.command[0] = CommandKind::control_input;
    act(m, d);
  }
  EXPECT_EQ(d.state[0].p_W, with_callbacks.data.state[0].p_W);
  EXPECT_EQ(d.state[0].q_WB.coeffs(), with_callbacks.data.state[0].q_WB.coeffs());
  EXPECT_EQ(d.w_cmd_rad_s[0], with_callbacks.data.w_cmd_rad_s[0]) << "act() mixes U into the rotor commands";
  EXPECT_GT((d.state[0].q_WB.angularDistance(test::vehicle(c).initial.state.q_WB)), 0.01) << "it did move";
}

TEST(Tick, RotorSpeedCommandsAreWhatTheMotorsHeadForOverTheTick) {
  SimConfig c = test::config_at({0.0, 0.0, 5.0}, Backend::analytical);
  test::vehicle(c).airframe.motor.time_constant_s = 0.0;  // ideal: reached at the tick's end
  const SimModel m = make_model(c);
  SimData d(m);
  const RotorVector w(650.0, 600.0, 640.0, 610.0);
  d.w_cmd_rad_s[0] = w;  // the default command kind is rotor_speeds
  step(m, d);
  EXPECT_LT((d.w_rad_s[0] - w).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(d.U[0], ControlInput::Zero()) << "nothing mixed";
}

// --- observers ------------------------------------------------------------------------------------

// Counts its calls and asks for every `period`-th tick.
class Counter final : public Observer {
 public:
  explicit Counter(std::int64_t period) : period_(period) {}
  std::int64_t observe(const SimModel&, const SimData& data) override {
    ticks.push_back(data.tick);
    return data.tick + period_;
  }
  void observe_contacts(const SimModel&, const SimData& data) override { contact_ticks.push_back(data.tick); }
  std::vector<std::int64_t> ticks, contact_ticks;

 private:
  std::int64_t period_;
};

TEST(Observers, AreCalledOnlyAtTheTicksTheyAskForAndOnContactChanges) {
  SimConfig c = test::config_at(Eigen::Vector3d::Zero());
  test::vehicle(c).initial.state.p_W.z() = test::rest_height_m(c) + 0.05;
  const SimModel m = make_model(c);
  SimData d(m);
  Counter every_7(7), every_100(100);
  attach(m, d, every_7);
  attach(m, d, every_100);
  InputSource off = test::motors_off();
  run(m, d, std::span(&off, 1), {.duration_s = 0.3});
  ASSERT_EQ(every_7.ticks.size(), 300u / 7 + 1);
  EXPECT_EQ(every_7.ticks[1], 7);
  EXPECT_EQ(every_100.ticks, (std::vector<std::int64_t>{0, 100, 200, 300}));
  // It falls 5 cm and lands once: one tick where contacts begin (and maybe a bounce).
  ASSERT_FALSE(every_7.contact_ticks.empty());
  EXPECT_LE(every_7.contact_ticks.size(), 4u);
  EXPECT_EQ(every_7.contact_ticks, every_100.contact_ticks);
}

TEST(Observers, ARecorderLogsEveryPeriodAndTheStartAndADetachedOneNothing) {
  SimConfig c = test::config_at({0.0, 0.0, 3.0});
  InputSource hover = test::hover_input(c);
  const SimModel m = make_model(c);
  SimData d(m);
  RowBuffer rows;
  Recorder recorder(10, {&rows});
  attach(m, d, recorder);
  run(m, d, std::span(&hover, 1), {.duration_s = 0.1});
  d.observers.detach(recorder);
  run(m, d, std::span(&hover, 1), {.duration_s = 0.2});
  ASSERT_EQ(rows.rows(0).size(), 11u);
  EXPECT_EQ(rows.rows(0).back().t_s, 0.1);
  EXPECT_EQ(rows.rows(0).front().state.p_W, test::vehicle(c).initial.state.p_W);
}

// --- reset -----------------------------------------------------------------------------------------

// A busy world: a mesh obstacle (a BVH), a box to land on, the ground, sensor noise.
SimConfig busy_world() {
  SimConfig c = test::config_at({0.0, 0.0, 0.8});
  Obstacle pad;
  pad.name = "pad";
  pad.shape = BoxShape{{0.5, 0.5, 0.25}};
  pad.p_W_m = {0.1, 0.0, 0.25};
  Obstacle pillar;
  pillar.name = "pillar";
  pillar.shape = MeshShape{asset_path("meshes/pillar.glb")};
  pillar.p_W_m = {3.0, 0.0, 0.0};
  c.world.obstacles = {pad, pillar};
  test::vehicle(c).sensors.noise = true;
  test::vehicle(c).initial.state.q_WB = quaternion_from_euler({0.3, 0.1, 0.0});  // lands on one leg first
  return c;
}

std::uint64_t episode_hash(const SimModel& m, SimData& d) {
  RowBuffer rows;
  Recorder recorder(1, {&rows});
  attach(m, d, recorder);
  InputSource off = test::motors_off();
  run(m, d, std::span(&off, 1), {.duration_s = 1.0});
  d.observers.detach(recorder);
  // The noise does not feed back (open loop): the last readings carry it.
  RowBuffer readings;
  LogRow sensed;
  sensed.state.w_B = d.sensors[0].imu.gyro_B_rad_s;
  sensed.state.p_W = d.sensors[0].pose.p_W_m;
  readings.on_row(0, sensed);
  return test::hash_log(rows.rows(0)) ^ test::hash_log(readings.rows(0));
}

TEST(Reset, KeepsTheWorldAndRepeatsAFreshEpisodeBitForBit) {
  const SimModel m = make_model(busy_world());
  SimData fresh(m);
  const std::uint64_t first = episode_hash(m, fresh);

  SimData d(m);
  const PhysicsBackend* world = d.physics.get();
  const long shared = m.collision.use_count();
  episode_hash(m, d);
  reset(m, d);
  EXPECT_EQ(d.tick, 0);
  EXPECT_EQ(d.state[0].p_W, test::vehicle(m.config).initial.state.p_W);
  EXPECT_EQ(episode_hash(m, d), first) << "a reset episode is a fresh one, contacts and noise included";
  EXPECT_EQ(d.physics.get(), world) << "the same world, not a new one";
  EXPECT_EQ(m.collision.use_count(), shared) << "the same shapes and BVHs, not copies";
  reset(m, d);
  EXPECT_EQ(episode_hash(m, d), first);
}

TEST(Reset, TakesASeedAndAnInitialState) {
  const SimModel m = make_model(busy_world());
  SimData d(m);
  const std::uint64_t seed_1 = episode_hash(m, d);
  reset(m, d, {.seed = 2});
  const std::uint64_t seed_2 = episode_hash(m, d);
  EXPECT_NE(seed_2, seed_1) << "the seed reaches the noise";
  reset(m, d, {.seed = 2});
  EXPECT_EQ(episode_hash(m, d), seed_2);

  InitialCondition high = test::vehicle(m.config).initial;
  high.state.p_W.z() = 5.0;
  reset(m, d, {.initial = {high}});
  EXPECT_EQ(d.state[0].p_W.z(), 5.0);
  EXPECT_EQ(d.sensors[0].range.valid, false) << "nothing sampled yet";
  step(m, d);
  EXPECT_NEAR(d.state[0].p_W.z(), 5.0, 1e-4) << "the physics moved it too";

  high.state.v_W.x() = std::nan("");
  EXPECT_THROW(reset(m, d, {.initial = {high}}), ConfigError);
  EXPECT_THROW(reset(m, d, {.initial = {high, high}}), ConfigError) << "one per vehicle";
}

TEST(Reset, SetStateTeleportsOneVehicle) {
  const SimModel m = make_model(test::config_at({0.0, 0.0, 2.0}));
  SimData d(m);
  RigidBodyState s;
  s.p_W = {1.0, 2.0, 3.0};
  s.v_W = {0.0, 0.0, 1.0};
  set_state(m, d, 0, s);
  step(m, d);
  // One semi-implicit Euler step, motors off: v = v0 - (g + D v0 / m) dt, then z = z0 + v dt.
  const AirframeParams& a = test::vehicle(m.config).airframe;
  const double v1 = 1.0 - (9.81 + a.linear_drag_kg_s.z() / a.mass_kg) * m.dt_s;
  EXPECT_NEAR(d.state[0].p_W.z(), 3.0 + v1 * m.dt_s, 1e-12);
  EXPECT_EQ(d.state[0].p_W.x(), 1.0);
}

// --- open-loop timing ---------------------------------------------------------------------------

// Hover plus a few rad/s that change slope every 0.1 s, up to 2 s.
RotorSpeedTable zigzag(double hover_rad_s) {
  std::vector<RotorSpeedRow> rows;
  for (int k = 0; k <= 20; ++k) {
    const double s = k % 2 == 0 ? 1.0 : -1.0;
    rows.push_back({0.1 * k, RotorVector::Constant(hover_rad_s) + s * RotorVector(4.0, -3.0, 2.5, -1.5) +
                                 RotorVector::Constant(1.0 * k)});
  }
  return RotorSpeedTable(rows);
}

using State = newton_euler::StateVector;

// Dormand-Prince 5(4) with error control: an integrator independent of the engine's RK4.
State dopri5(const std::function<State(double, const State&)>& f, State x, double t0, double t1) {
  constexpr double a21 = 1.0 / 5, a31 = 3.0 / 40, a32 = 9.0 / 40, a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
  constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                   a65 = -5103.0 / 18656;
  constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
  constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200, e6 = 22.0 / 525,
                   e7 = -1.0 / 40;
  double t = t0, h = 1e-4;
  while (t < t1) {
    h = std::min(h, t1 - t);
    const State k1 = f(t, x);
    const State k2 = f(t + h / 5, x + h * a21 * k1);
    const State k3 = f(t + 3 * h / 10, x + h * (a31 * k1 + a32 * k2));
    const State k4 = f(t + 4 * h / 5, x + h * (a41 * k1 + a42 * k2 + a43 * k3));
    const State k5 = f(t + 8 * h / 9, x + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4));
    const State k6 = f(t + h, x + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5));
    const State x5 = x + h * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
    const State k7 = f(t + h, x5);
    const State err = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
    const double ratio =
        (err.array() / (1e-13 + 1e-13 * x.cwiseAbs().cwiseMax(x5.cwiseAbs()).array())).abs().maxCoeff();
    if (ratio <= 1.0) t += h, x = x5;
    h *= std::clamp(0.9 * std::pow(std::max(ratio, 1e-10), -0.2), 0.2, 5.0);
  }
  return x;
}

void expect_table_followed_exactly(double physics_rate_hz) {
  SimConfig c = test::config_at({0.0, 0.0, 10.0}, Backend::analytical);
  c.physics_rate_hz = physics_rate_hz;
  AirframeParams& a = test::vehicle(c).airframe;
  a.motor.time_constant_s = 0.0;
  const RotorSpeedTable table = zigzag(test::hover_speed_rad_s(c));
  test::vehicle(c).initial.rotor_speeds_rad_s = table.at(0.0);
  const auto r = test::run_for(c, table, 2.0);

  // The rotor speeds are the table's at every logged instant.
  double worst_w = 0.0;
  for (const LogRow& row : r.log) worst_w = std::max(worst_w, (row.w_rad_s - table.at(row.t_s)).cwiseAbs().maxCoeff());
  EXPECT_LT(worst_w, 1e-9);

  // The trajectory is the ODE's with w(t) from the table, to 1e-6 m: integrate each
  // 0.1 s piece (where the speeds are linear) adaptively, and compare at its end.
  const auto f_at = [&](const RotorSpeedRow& from, const RotorSpeedRow& to) {
    const RotorVector slope = (to.w_rad_s - from.w_rad_s) / (to.t_s - from.t_s);
    return [&, slope, from](double t, const State& x) {
      return newton_euler::derivative(a, c.world.g_W_m_s2, x, RotorState{from.w_rad_s + slope * (t - from.t_s), slope},
                                       AirAtBody{});
    };
  };
  State x = newton_euler::pack(test::vehicle(c).initial.state);
  const std::vector<RotorSpeedRow>& rows = table.rows();
  double worst_p = 0.0;
  const auto ticks_per_piece = static_cast<std::size_t>(std::llround(0.1 * physics_rate_hz));
  for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
    x = dopri5(f_at(rows[k], rows[k + 1]), x, rows[k].t_s, rows[k + 1].t_s);
    const LogRow& row = r.log[(k + 1) * ticks_per_piece];
    ASSERT_NEAR(row.t_s, rows[k + 1].t_s, 1e-12);
    worst_p = std::max(worst_p, (row.state.p_W - x.segment<3>(0)).norm());
  }
  EXPECT_LE(worst_p, 1e-6);
  const double moved_m = (r.data.state[0].p_W - test::vehicle(c).initial.state.p_W).norm();
  EXPECT_GT(moved_m, 0.05) << "the table must move the vehicle for the test to mean anything";
  std::printf(
      "open loop at %.0f Hz: rotor speeds within %.1e rad/s of the table, position within %.2e m of "
      "Dormand-Prince (moved %.3f m)\n",
      physics_rate_hz, worst_w, worst_p, moved_m);
}

TEST(OpenLoopTiming, IdealMotorsFollowTheTableAt1kHz) { expect_table_followed_exactly(1000.0); }
TEST(OpenLoopTiming, IdealMotorsFollowTheTableAt2kHz) { expect_table_followed_exactly(2000.0); }

}  // namespace
}  // namespace quadsim
