// The simulation loop: config validation, mesh errors, input sources, control rate,
// logging, divergence and stopping.

#include <gtest/gtest.h>

#include <atomic>

#include "engine_test_util.hpp"

namespace quadsim {
namespace {

std::string error_of(const SimConfig& c) {
  try {
    make_model(c);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(SimModelErrors, MeshErrorsNameTheFile) {
  const std::filesystem::path data = QUADSIM_TEST_DATA_DIR "/meshes";
  SimConfig c;
  c.vehicle.mesh_file = data / "missing.obj";
  EXPECT_THROW(make_model(c), MeshError);
  EXPECT_NE(error_of(c).find("missing.obj"), std::string::npos) << error_of(c);

  c.vehicle.mesh_file = data;  // a directory: not readable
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

TEST(SimModelErrors, ConfigErrorsNameTheField) {
  SimConfig c;
  c.control_rate_hz = 300.0;  // 1000 / 300 is not whole
  EXPECT_NE(error_of(c).find("control_rate_hz"), std::string::npos) << error_of(c);
  c = SimConfig{};
  c.vehicle.collision_margin_m = 0.04;
  EXPECT_NE(error_of(c).find("collision_margin_m"), std::string::npos) << error_of(c);
  c = SimConfig{};
  c.world.obstacles.resize(2);
  c.world.obstacles[0].name = c.world.obstacles[1].name = "twin";
  EXPECT_NE(error_of(c).find("not unique"), std::string::npos) << error_of(c);
  c.world.obstacles[1].name = "ground";
  EXPECT_NE(error_of(c).find("obstacles[1].name"), std::string::npos) << error_of(c);
  c = SimConfig{};
  c.airframe.mass_kg = -1.0;
  EXPECT_NE(error_of(c).find("mass_kg"), std::string::npos) << error_of(c);
}

TEST(SimModelErrors, GroundMustCoverTheDivergenceLimit) {
  SimConfig c;
  c.world.ground.half_size_m = c.limits.max_position_m;  // the vehicle's own size does not fit
  EXPECT_NE(error_of(c).find("world.ground.half_size_m"), std::string::npos) << error_of(c);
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
  const SimModel m = make_model(c);
  EXPECT_EQ(m.body_name(0), "ground");
  EXPECT_EQ(m.body_name(7), "rock");
  EXPECT_EQ(m.obstacle_meshes[4].parts.front().name, "arch");
  SimData d(m);
  InputSource input = test::hover_input(c);
  run(m, d, input, {.duration_s = 0.05});
  EXPECT_EQ(d.status.reason, StopReason::duration);
  EXPECT_TRUE(d.contact_history.empty());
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
  c.log_decimation = 10;
  c.initial.w_rad_s.setConstant(test::hover_speed_rad_s(c));
  int calls = 0;
  double seen_dt_s = 0.0;
  const double hover_N = c.airframe.mass_kg * 9.81;
  InputSource input = ClosedLoop{[](double) {
                                   return Reference{.p_W = {0.0, 0.0, 2.0}};
                                 },
                                 [&](const Reference&, const FlightMeasurement& m, double dt_s) {
                                   ++calls;
                                   seen_dt_s = dt_s;
                                   EXPECT_NEAR(m.p_W.z(), 2.0, 1e-6);
                                   return ControlInput(hover_N, 0.0, 0.0, 0.0);
                                 }};
  const auto r = test::run_for(c, input, 1.0);
  EXPECT_EQ(calls, 250);
  EXPECT_DOUBLE_EQ(seen_dt_s, 0.004);
  ASSERT_EQ(r.data.log.size(), 101u);  // t = 0 and every 10 ms
  EXPECT_NEAR(r.data.log[1].t_s, 0.01, 1e-15);
  EXPECT_NEAR(r.data.log.back().U[0], hover_N, 1e-12);
  EXPECT_NEAR(r.data.log.back().reference.p_W.z(), 2.0, 0.0);
}

TEST(SimLoop, BothBackendsStartFromTheSameStateAndShareTheLoop) {
  for (Backend b : {Backend::bullet, Backend::analytical}) {
    SimConfig c = test::config_at({0.0, 0.0, 3.0}, b);
    InputSource input = test::hover_input(c);
    const auto r = test::run_for(c, input, 0.2);
    EXPECT_EQ(r.data.log.front().state.p_W, c.initial.state.p_W);
    EXPECT_NEAR(r.data.state.p_W.z(), 3.0, 1e-9);
    EXPECT_EQ(r.data.tick, 200);
  }
}

TEST(SimLoop, RunawayStateStopsTheRunWithAReason) {
  SimConfig c = test::config_at({0.0, 0.0, 9990.0}, Backend::analytical);
  c.initial.state.v_W = {0.0, 0.0, 20.0};
  const auto high = test::run_for(c, test::motors_off(), 5.0);
  EXPECT_EQ(high.data.status.reason, StopReason::diverged);
  EXPECT_NE(high.data.status.detail.find("|p_W|"), std::string::npos) << high.data.status.detail;
  EXPECT_LT(high.data.status.t_s, 1.0);

  c = test::config_at({0.0, 0.0, 5.0}, Backend::analytical);
  c.initial.state.w_B = {0.0, 0.0, 1500.0};
  const auto spin = test::run_for(c, test::motors_off(), 1.0);
  EXPECT_EQ(spin.data.status.reason, StopReason::diverged);
  EXPECT_NE(spin.data.status.detail.find("|w_B|"), std::string::npos) << spin.data.status.detail;
  EXPECT_EQ(spin.data.tick, 1);

  c.initial.state.v_W.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(error_of(c).find("initial.state"), std::string::npos) << "a non-finite start is a config error";
}

TEST(SimLoop, StopFlagStopsCleanlyAndRunCanContinue) {
  SimConfig c = test::config_at({0.0, 0.0, 3.0});
  InputSource input = test::hover_input(c);
  const SimModel m = make_model(c);
  SimData d(m);
  std::atomic<bool> stop{true};
  EXPECT_EQ(run(m, d, input, {.duration_s = 1.0, .stop_flag = &stop}).reason, StopReason::stop_requested);
  EXPECT_EQ(d.tick, 0);
  stop = false;
  EXPECT_EQ(run(m, d, input, {.duration_s = 0.5, .stop_flag = &stop}).reason, StopReason::duration);
  EXPECT_EQ(d.tick, 500);
  EXPECT_EQ(run(m, d, input, {.duration_s = 0.7}).reason, StopReason::duration);
  EXPECT_EQ(d.tick, 700);
}

}  // namespace
}  // namespace quadsim
