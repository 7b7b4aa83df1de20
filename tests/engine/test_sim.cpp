// The simulation loop: config validation, mesh errors, input sources, control rate,
// logging, divergence and stopping.

#include <gtest/gtest.h>

#include <csignal>

#include <atomic>

#include "engine_test_util.hpp"
#include "quadsim/fields/config_error.hpp"

namespace quadsim {
namespace {

using test::error_of;

TEST(SimModelErrors, MeshErrorsNameTheFile) {
  const std::filesystem::path data = QUADSIM_TEST_DATA_DIR "/meshes";
  SimConfig c;
  test::vehicle(c).vehicle.mesh_file = data / "missing.obj";
  EXPECT_THROW(make_model(c), MeshError);
  EXPECT_NE(error_of(c).find("missing.obj"), std::string::npos) << error_of(c);

  test::vehicle(c).vehicle.mesh_file = data;  // a directory: not readable
  EXPECT_NE(error_of(c).find("not readable"), std::string::npos) << error_of(c);

  c = SimConfig{};
  Obstacle rock;
  rock.name = "rock";
  rock.shape = MeshShape{data / "empty.obj"};
  c.world.obstacles.push_back(rock);
  EXPECT_THROW(make_model(c), MeshError);
  EXPECT_NE(error_of(c).find("empty.obj"), std::string::npos) << error_of(c);
  EXPECT_NE(error_of(c).find("no vertices"), std::string::npos) << error_of(c);
}

// The field, as data, for whoever maps it to a line of a file.
std::string field_of(const SimConfig& c) {
  try {
    make_model(c);
  } catch (const ConfigError& e) {
    return e.field().str();
  }
  return "";
}

TEST(SimModelErrors, ConfigErrorsNameTheField) {
  SimConfig c;
  c.control_rate_hz = 300.0;  // 1000 / 300 is not whole
  EXPECT_EQ(field_of(c), "control_rate_hz") << error_of(c);
  c = SimConfig{};
  c.physics_rate_hz = 1e9;
  EXPECT_EQ(field_of(c), "physics_rate_hz") << error_of(c);
  c = SimConfig{};
  test::vehicle(c).sensors.pose.rate_hz = 1e-9;  // 1e12 ticks per sample: more than an int
  EXPECT_EQ(field_of(c), "vehicles[0].sensors.pose.rate_hz") << error_of(c);
  c = SimConfig{};
  c.vehicles.push_back(c.vehicles.front());
  EXPECT_EQ(field_of(c), "vehicles[1].name") << "names are unique: " << error_of(c);
  c = SimConfig{};
  test::vehicle(c).vehicle.collision_margin_m = 0.04;
  EXPECT_NE(error_of(c).find("collision_margin_m"), std::string::npos) << error_of(c);
  c = SimConfig{};
  c.world.obstacles.resize(2);
  c.world.obstacles[0].name = c.world.obstacles[1].name = "twin";
  EXPECT_NE(error_of(c).find("not unique"), std::string::npos) << error_of(c);
  c.world.obstacles[1].name = "ground";
  EXPECT_NE(error_of(c).find("obstacles[1].name"), std::string::npos) << error_of(c);
  c = SimConfig{};
  test::vehicle(c).airframe.mass_kg = -1.0;
  EXPECT_EQ(field_of(c), "vehicles[0].airframe.mass_kg") << error_of(c);
  EXPECT_EQ(error_of(c), "vehicles[0].airframe.mass_kg must be > 0 (got -1)");
}

TEST(SimModelErrors, GroundMustCoverTheDivergenceLimit) {
  SimConfig c;
  c.world.ground.half_size_m = c.limits.max_position_m;  // the vehicle's own size does not fit
  EXPECT_EQ(field_of(c), "world.ground.half_size_m") << error_of(c);
  try {
    make_model(c);
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.fields(), (std::vector<FieldPath>{FieldPath::parse("world.ground.half_size_m"), FieldPath::parse("limits.max_position_m")}));
  }
  c.limits.max_position_m = 100.0;
  EXPECT_EQ(error_of(c), "");
  c.world.ground.enabled = false;  // no ground, nothing to leave
  c.limits.max_position_m = 1e6;
  EXPECT_EQ(error_of(c), "");
}

TEST(SimModel, BuildsEveryObstacleKind) {
  SimConfig c = test::config_at({0.0, 0.0, 5.0});
  const auto add = [&](const char* name, ObstacleShape shape, double x) {
    Obstacle o;
    o.name = name;
    o.shape = std::move(shape);
    o.p_W_m = {x, 3.0, 0.0};
    c.world.obstacles.push_back(o);
  };
  add("box", BoxShape{}, 0.0);
  add("ball", SphereShape{}, 2.0);
  add("drum", CylinderShape{}, 4.0);
  add("pill", CapsuleShape{}, 6.0);
  add("arch", MeshShape{asset_path("meshes/arch.stl")}, 8.0);
  add("pillar", MeshShape{asset_path("meshes/pillar.glb")}, 10.0);
  add("rock", MeshShape{asset_path("meshes/rock.gltf")}, 12.0);
  InputSource input = test::hover_input(c);
  const auto r = test::run_for(c, input, 0.05);
  EXPECT_EQ(r.model.body_name(0), "ground");
  EXPECT_EQ(r.model.body_name(7), "rock");
  EXPECT_EQ(r.model.body_name(8), "vehicle") << "one id space: ground, obstacles, vehicles";
  EXPECT_EQ(r.model.vehicle_body_id(0), 8);
  EXPECT_EQ(r.model.obstacle_meshes[4]->parts.front().name, "arch");
  EXPECT_EQ(r.model.obstacle_meshes[0], nullptr) << "primitives have no mesh";
  EXPECT_EQ(r.data.status.reason, StopReason::duration);
  EXPECT_TRUE(r.contacts.empty());
}

TEST(RotorSpeedTable, InterpolatesLinearlyAndHoldsOutside) {
  const RotorSpeedTable t({{1.0, RotorVector::Constant(100.0)}, {3.0, RotorVector(300.0, 200.0, 100.0, 0.0)}});
  EXPECT_EQ(t.at(0.0), RotorVector::Constant(100.0));
  EXPECT_EQ(t.at(2.0), RotorVector(200.0, 150.0, 100.0, 50.0));
  EXPECT_EQ(t.at(9.0), RotorVector(300.0, 200.0, 100.0, 0.0));
  EXPECT_THROW(RotorSpeedTable({}), std::invalid_argument);
  EXPECT_THROW(RotorSpeedTable({{1.0, RotorVector::Zero()}, {1.0, RotorVector::Zero()}}), std::invalid_argument);
  EXPECT_THROW(RotorSpeedTable({{0.0, RotorVector::Constant(-1.0)}}), std::invalid_argument);
}

TEST(SimLoop, ControllerRunsAtTheControlRateAndLogIsDecimated) {
  SimConfig c = test::config_at({0.0, 0.0, 2.0});
  c.control_rate_hz = 250.0;
  test::vehicle(c).initial.rotor_speeds_rad_s.setConstant(test::hover_speed_rad_s(c));
  int calls = 0;
  double seen_dt_s = 0.0;
  const double hover_N = test::vehicle(c).airframe.mass_kg * 9.81;
  InputSource input = ClosedLoop{[](double) {
                                   return Reference{.p_W = {0.0, 0.0, 2.0}};
                                 },
                                 [&](const ControllerInput& in) {
                                   ++calls;
                                   seen_dt_s = in.dt_s;
                                   EXPECT_NEAR(in.measurement.p_W.z(), 2.0, 1e-6);
                                   return ControllerOutput{.U = ControlInput(hover_N, 0.0, 0.0, 0.0)};
                                 }};
  const auto r = test::run_for(c, input, 1.0, /*log_every=*/10);
  EXPECT_EQ(calls, 250);
  EXPECT_DOUBLE_EQ(seen_dt_s, 0.004);
  ASSERT_EQ(r.log.size(), 101u);  // t = 0 and every 10 ms
  EXPECT_NEAR(r.log[1].t_s, 0.01, 1e-15);
  EXPECT_NEAR(r.log.back().U[0], hover_N, 1e-12);
  EXPECT_NEAR(r.log.back().reference.p_W.z(), 2.0, 0.0);
}

TEST(SimLoop, BothBackendsStartFromTheSameStateAndShareTheLoop) {
  for (Backend b : {Backend::bullet, Backend::analytical}) {
    SimConfig c = test::config_at({0.0, 0.0, 3.0}, b);
    InputSource input = test::hover_input(c);
    const auto r = test::run_for(c, input, 0.2);
    EXPECT_EQ(r.log.front().state.p_W, test::vehicle(c).initial.state.p_W);
    EXPECT_NEAR(r.data.state[0].p_W.z(), 3.0, 1e-9);
    EXPECT_EQ(r.data.tick, 200);
  }
}

TEST(SimLoop, RunawayStateStopsTheRunWithAReason) {
  SimConfig c = test::config_at({0.0, 0.0, 9990.0}, Backend::analytical);
  test::vehicle(c).initial.state.v_W = {0.0, 0.0, 20.0};
  const auto high = test::run_for(c, test::motors_off(), 5.0);
  EXPECT_EQ(high.data.status.reason, StopReason::diverged);
  EXPECT_NE(high.data.status.detail.find("|p_W|"), std::string::npos) << high.data.status.detail;
  EXPECT_LT(high.data.status.t_s, 1.0);

  c = test::config_at({0.0, 0.0, 5.0}, Backend::analytical);
  test::vehicle(c).initial.state.w_B = {0.0, 0.0, 1500.0};
  const auto spin = test::run_for(c, test::motors_off(), 1.0);
  EXPECT_EQ(spin.data.status.reason, StopReason::diverged);
  EXPECT_NE(spin.data.status.detail.find("|w_B|"), std::string::npos) << spin.data.status.detail;
  EXPECT_EQ(spin.data.tick, 1);

  test::vehicle(c).initial.state.v_W.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(error_of(c).find("initial.state"), std::string::npos) << "a non-finite start is a config error";
}

TEST(SimLoop, StopFlagStopsCleanlyAndRunCanContinue) {
  SimConfig c = test::config_at({0.0, 0.0, 3.0});
  InputSource input = test::hover_input(c);
  const SimModel m = make_model(c);
  SimData d(m);
  const std::span inputs(&input, 1);
  StopFlag stop{SIGTERM};
  EXPECT_EQ(run(m, d, inputs, {.duration_s = 1.0, .stop_flag = &stop}).reason, StopReason::stop_requested);
  EXPECT_EQ(d.tick, 0);
  stop = 0;
  EXPECT_EQ(run(m, d, inputs, {.duration_s = 0.5, .stop_flag = &stop}).reason, StopReason::duration);
  EXPECT_EQ(d.tick, 500);
  EXPECT_EQ(run(m, d, inputs, {.duration_s = 0.7}).reason, StopReason::duration);
  EXPECT_EQ(d.tick, 700);
  step(m, d, inputs);  // stepping on after a run reached its duration
  EXPECT_EQ(d.tick, 701);
  EXPECT_EQ(d.status.reason, StopReason::none);
}

}  // namespace
}  // namespace quadsim
