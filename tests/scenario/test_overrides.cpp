// Overrides (from the command line, or a sweep) replace values by key path before they are
// read: they are validated like the file's own, an error in one names its origin, and one
// that names no key is an error with a suggestion.

#include <gtest/gtest.h>

#include "quadsim/scenario/config/scenario.hpp"

namespace quadsim {
namespace {

const std::string kHover = "duration_s: 2\ninitial:\n  p_W_m: [0, 0, 1]\n";

Scenario with(const std::vector<Override>& overrides, const std::string& yaml = kHover) {
  return parse_scenario(yaml, "hover.yaml", {overrides});
}

std::string error_of(const std::vector<Override>& overrides, const std::string& yaml = kHover) {
  try {
    with(overrides, yaml);
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.what(), e.diagnostic().format());
    return e.what();
  }
  return "no error";
}

TEST(Overrides, ReplaceScalarsListElementsAndMappings) {
  const Scenario s = with({{"airframe.mass_kg", "0.5", "--set"},
                           {"initial.p_W_m[2]", "3", "--set"},
                           {"initial.v_W_m_s[0]", "1.5", "--set"},  // the file has no v_W_m_s: its default, then this
                           {"controller", "{type: fuzzy, mass_error: 0.1}", "--controller"}});
  const VehicleConfig& v = s.model->config.vehicles[0];
  EXPECT_EQ(v.airframe.mass_kg, 0.5);
  EXPECT_EQ(v.initial.state.p_W, Eigen::Vector3d(0, 0, 3));
  EXPECT_EQ(v.initial.state.v_W, Eigen::Vector3d(1.5, 0, 0));
  EXPECT_EQ(s.pilots[0].controller, "fuzzy");
  EXPECT_EQ(numbers_at(s, "controller.mass_error"), std::vector<double>{0.1});
  EXPECT_EQ(reference_at(s.pilots[0].reference, 1.0).p_W.z(), 3.0) << "the hold follows the override";
}

TEST(Overrides, TheLastOfTwoForOneKeyWins) {
  EXPECT_EQ(with({{"seed", "4", "a"}, {"seed", "9", "b"}}).model->config.seed, 9u);
}

TEST(Overrides, AnInvalidValueIsReportedAtItsOrigin) {
  EXPECT_EQ(error_of({{"airframe.mass_kg", "-1", "command line --set airframe.mass_kg=-1"}}),
            "command line --set airframe.mass_kg=-1: 'airframe.mass_kg' must be > 0 (got -1)");
  EXPECT_EQ(error_of({{"seed", "-4", "command line --seed -4"}}),
            "command line --seed -4: 'seed' must be >= 0 (got -4)");
  EXPECT_EQ(error_of({{"duration_s", "ten", "sweep.yaml:3:5"}}),
            "sweep.yaml:3:5: 'duration_s' must be a finite number, got 'ten'");
  EXPECT_EQ(error_of({{"initial.p_W_m", "[1, 2]", "--set"}}), "--set: 'initial.p_W_m' must be a list of 3 numbers");
  EXPECT_EQ(error_of({{"controller", "{type: lqr}", "--controller lqr"}}),
            "--controller lqr: 'controller.type' must be one of 'pd', 'fuzzy', 'open_loop', 'cascaded_pid', 'se3', 'sitl', got 'lqr'; did you mean "
            "'pd'?");
  EXPECT_EQ(error_of({{"name", "[", "--set name=["}}).rfind("--set name=[: the value '[' of 'name' is not YAML", 0),
            0u);
}

TEST(Overrides, AnUnknownKeyPathIsAnErrorWithASuggestion) {
  EXPECT_EQ(error_of({{"airframe.mas_kg", "1", "--set airframe.mas_kg=1"}}),
            "--set airframe.mas_kg=1: unknown key path 'airframe.mas_kg'; did you mean 'airframe.mass_kg'?");
  EXPECT_EQ(error_of({{"sensor.noise", "true", "--set sensor.noise=true"}}),
            "--set sensor.noise=true: unknown key path 'sensor.noise'; did you mean 'sensors'?");
  EXPECT_EQ(error_of({{"initial.p_W_m[3]", "1", "--set"}}), "--set: unknown key path 'initial.p_W_m[3]'");
}

TEST(Overrides, AProblemTheyCauseElsewhereSaysSo) {
  // Valid on the analytical backend; on Bullet the ground must outlast the position limit.
  const std::string yaml = "backend: analytical\nlimits:\n  max_position_m: 2.0e5\n";
  EXPECT_EQ(error_of({}, yaml), "no error");
  EXPECT_EQ(error_of({{"backend", "bullet", "command line --backend bullet"}}, yaml),
            "hover.yaml:3:19: 'world.ground.half_size_m' must be >= limits.max_position_m + the vehicle's radius = "
            "200000 m (got 100000 m): the vehicle could leave the ground (with command line --backend bullet)");
}

}  // namespace
}  // namespace quadsim
