// The scenario loader: a full file read into the model, the pilots and the expectations;
// defaults; and what it returns is validated and loaded once.

#include <gtest/gtest.h>

#include <cmath>

#include "quadsim/scenario/config/controller_registry.hpp"
#include "quadsim/scenario/config/scenario.hpp"

namespace quadsim {
namespace {

TEST(Loader, ReadsAShippedScenario) {
  const Scenario s = load_scenario(asset_path("scenarios/collision/pole.yaml"));
  EXPECT_EQ(s.name, "pole");
  EXPECT_EQ(s.duration_s, 5.0);
  const SimConfig& c = s.model->config;
  ASSERT_EQ(c.world.obstacles.size(), 1u);
  const Obstacle& pole = c.world.obstacles[0];
  const auto* cylinder = std::get_if<CylinderShape>(&pole.shape);
  ASSERT_NE(cylinder, nullptr);
  EXPECT_EQ(cylinder->radius_m, 0.02);
  EXPECT_EQ(pole.p_W_m, Eigen::Vector3d(1.5, 0.3, 1.5));
  ASSERT_EQ(s.pilots.size(), 1u);
  const Pilot& pilot = s.pilots[0];
  EXPECT_EQ(pilot.controller, "pd");
  EXPECT_NE(resolved_scenario_yaml(s).find("config: " + asset_path("rules/pd.yaml").string()), std::string::npos)
      << "the shipped design, named by its file:\n"
      << resolved_scenario_yaml(s);
  ASSERT_TRUE(std::holds_alternative<WaypointReference>(pilot.reference));
  EXPECT_EQ(std::get<WaypointReference>(pilot.reference).waypoints.size(), 2u);
  ASSERT_EQ(s.expectations.size(), 1u);
  EXPECT_EQ(std::get<CollidesWith>(s.expectations[0].kind).part, "rotor_4");
  // Rotors start at hover speed unless the file says otherwise.
  EXPECT_NEAR(c.vehicles[0].initial.rotor_speeds_rad_s[0], hover_rotor_speed_rad_s(c.vehicles[0].airframe, 9.81), 1e-9);
  EXPECT_EQ(s.model->vehicles[0].mesh->parts.size(), 17u) << "the vehicle mesh, loaded with the model";
}

TEST(Loader, DefaultReferenceHoldsTheInitialPose) {
  const Scenario s = parse_scenario("initial: {p_W_m: [1, 2, 3], euler_deg: [0, 0, 90]}\n", "hold.yaml");
  EXPECT_EQ(s.name, "hold");
  const Reference r = reference_at(s.pilots[0].reference, 5.0);
  EXPECT_EQ(r.p_W, Eigen::Vector3d(1, 2, 3));
  EXPECT_NEAR(r.psi_rad, M_PI / 2.0, 1e-12);
}

TEST(Loader, OpenLoopRotorsStartAtTheTablesFirstSpeeds) {
  const Scenario s = parse_scenario(
      "controller: {type: open_loop, rotor_speeds_rad_s: [[0, 500, 510, 520, 530], [1, 600, 600, 600, 600]]}\n",
      "table.yaml");
  EXPECT_EQ(s.model->config.vehicles[0].initial.rotor_speeds_rad_s, RotorVector(500, 510, 520, 530));
  EXPECT_EQ(initial_reference(s, 0).p_W, Eigen::Vector3d::Zero()) << "open loop: no set point";
}

TEST(Loader, FinalReferenceIsTheSetPointOfTheLastLoggedRow) {
  // 2 s at 1 kHz, control at 500 Hz, logged every 3 ticks: the last row is tick 1998,
  // carrying the set point of control tick 1996 (the ramp's 1.996 s value).
  const Scenario s = parse_scenario(
      "duration_s: 2\noutputs: {telemetry_decimation: 3}\n"
      "reference: {type: axes, z: {type: ramp, t_start_s: 0, t_end_s: 4, initial: 0, final: 4}}\n",
      "ramp.yaml");
  EXPECT_DOUBLE_EQ(final_reference(s, 0).p_W.z(), 1.996);
  EXPECT_EQ(initial_reference(s, 0).p_W.z(), 0.0);
}

// A PD design inline flies as the same design in a file; its own numbers count.
TEST(Loader, InlinePdDesignIsTheFilesDesign) {
  const std::string loops =
      "duration_s: 1\ninitial: {p_W_m: [0, 0, 1]}\nreference: {type: axes, z: 1.5}\n"
      "controller:\n  type: pd\n  config:\n    loops:\n"
      "      x: {poles_rad_s: [1.2, 3.0], derivative_filter_rad_s: 30.0}\n"
      "      y: {poles_rad_s: [1.2, 3.0], derivative_filter_rad_s: 30.0}\n"
      "      phi: {poles_rad_s: [8.0, 25.0], derivative_filter_rad_s: 100.0}\n"
      "      theta: {poles_rad_s: [8.0, 25.0], derivative_filter_rad_s: 100.0}\n"
      "      psi: {poles_rad_s: [4.0, 15.0], derivative_filter_rad_s: 100.0}\n";
  const auto z_loop = [](const char* slow) {
    return std::string("      z: {poles_rad_s: [") + slow + ", 25.0], derivative_filter_rad_s: 30.0}\n";
  };
  const auto final_z = [](const Scenario& s) {
    SimData d(*s.model);
    std::vector<InputSource> inputs = make_inputs(s);
    run(*s.model, d, inputs, {s.duration_s});
    return d.state[0].p_W.z();
  };
  const Scenario file = parse_scenario(loops.substr(0, loops.find("controller:")) + "controller: {type: pd}\n", "file.yaml");
  const Scenario shipped = parse_scenario(loops + z_loop("2.5"), "inline.yaml");
  const Scenario faster = parse_scenario(loops + z_loop("5.0"), "inline.yaml");
  EXPECT_EQ(numbers_at(faster, "controller.config.loops.z.poles_rad_s"), (std::vector<double>{5.0, 25.0}));
  EXPECT_EQ(resolved_scenario_yaml(shipped).find("rules/pd.yaml"), std::string::npos) << "written inline";
  EXPECT_EQ(final_z(file), final_z(shipped)) << "the same design flies the same flight, bit for bit";
  EXPECT_GT(final_z(faster), final_z(shipped)) << "a faster altitude loop climbs further in 1 s";
}

}  // namespace
}  // namespace quadsim

namespace quadsim {
namespace {

// The writer leaves out what a reader would default to: a controller type whose
// parameters are all its own defaults is still not the default type, so it is written.
TEST(Loader, AWrittenSpecKeepsAControllerTypeWithItsDefaults) {
  for (const char* type : {"se3", "cascaded_pid"}) {
    const Scenario s = parse_scenario(std::string("controller: {type: ") + type + "}\n", "typed.yaml");
    const std::string yaml = resolved_scenario_yaml(s);
    EXPECT_NE(yaml.find(std::string("controller:\n  type: ") + type + "\n"), std::string::npos) << yaml;
    EXPECT_EQ(parse_scenario(yaml, "again.yaml").pilots.front().controller, type);
  }
}

// Videos, plots and reports name a controller by its type's one display name.
TEST(Loader, EachControllerTypeHasOneDisplayName) {
  const std::pair<const char*, const char*> names[] = {{"pd", "PD"}, {"fuzzy", "T-S fuzzy"}, {"cascaded_pid", "cascaded PID"},
                                                       {"se3", "SE(3)"}, {"open_loop", "open loop"}, {"sitl", "SITL"}};
  for (const auto& [type, display] : names) {
    const ControllerType* t = default_controllers()->find(type);
    ASSERT_NE(t, nullptr) << type;
    EXPECT_EQ(display_name(*t), display);
  }
  EXPECT_EQ(parse_scenario("controller: {type: se3}\n", "typed.yaml").pilots.front().controller_display, "SE(3)");
  ControllerType own;
  own.name = "mine";
  EXPECT_EQ(display_name(own), "mine") << "a type without a display name shows its name";
}

}  // namespace
}  // namespace quadsim
