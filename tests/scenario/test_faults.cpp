// Faults in a scenario file (docs/faults.md): typed keys that read, override, set and
// write back like any other; bad ones named at their key; telemetry's fault columns and
// summary.json's list; the failsafe expectations judged against what the flight did.

#include <gtest/gtest.h>

#include <sstream>

#include "quadsim/scenario/run/run.hpp"
#include "quadsim/scenario/run/telemetry.hpp"
#include "scratch.hpp"

namespace quadsim {
namespace {

using test::scenario_error;

RunRequest writing_to(const std::filesystem::path& out) {
  RunRequest r;
  r.out_dir = out;
  return r;
}

// A PD hover at 2 m whose rotor 3 stops at 1 s.
const char* kRotorOut = R"(duration_s: 3
initial: {p_W_m: [0, 0, 2]}
reference: {type: axes, z: 2}
faults:
  - {kind: rotor_stop, rotor: 3, at_s: 1}
)";

TEST(FaultSpec, ReadsOverridesAndWritesBackAsTypedFields) {
  LoadOptions options;
  options.overrides = {{"faults[0].at_s", "1.5", "command line --set faults[0].at_s=1.5"}};
  const Scenario s = compile(parse_scenario_spec(kRotorOut, "rotor_out.yaml", options));
  ASSERT_EQ(s.model->config.faults.size(), 1U);
  const Fault& f = s.model->config.faults[0];
  EXPECT_EQ(std::get<RotorStop>(f.kind).rotor, 3);
  EXPECT_EQ(f.timing.at_s, 1.5);
  EXPECT_EQ(f.timing.end_s, kInf);
  EXPECT_EQ(s.model->vehicles[0].faults, std::vector<int>{0});
  // A sweep's typed edit changes the kind and its size; the spec writes back and reads the same.
  ScenarioSpec spec = parse_scenario_spec(kRotorOut, "rotor_out.yaml");
  set_value(spec, "faults[0].kind", std::string("rotor_thrust_loss"), "sweep draw");
  set_value(spec, "faults[0].fraction", 0.25, "sweep draw");
  set_value(spec, "faults[0].rotor", std::int64_t{2}, "sweep draw");
  const std::string yaml = scenario_yaml(spec);
  const Scenario again = parse_scenario(yaml, "again.yaml");
  const auto& loss = std::get<RotorThrustLoss>(again.model->config.faults[0].kind);
  EXPECT_EQ(loss.rotor, 2);
  EXPECT_EQ(loss.fraction, 0.25);
  EXPECT_EQ(numbers_at(again, "faults[0].at_s"), std::vector<double>{1.0});
}

TEST(FaultSpec, BadFaultsAreNamedAtTheirKey) {
  EXPECT_EQ(scenario_error("faults: [{kind: rotor_stop, rotor: 0}]\n", "f.yaml"),
            "f.yaml:1:36: 'faults[0].rotor' must be in [1, 64] (got 0)");
  EXPECT_EQ(scenario_error("faults: [{kind: rotor_stop, rotor: 6}]\n", "f.yaml"),
            "f.yaml:1:36: 'faults[0].rotor' must be a rotor of the vehicle's plus layout, 1..4 (got 6)");
  EXPECT_EQ(scenario_error("faults: [{kind: rotor_thrust_loss, rotor: 1, fraction: -0.1}]\n", "f.yaml"),
            "f.yaml:1:56: 'faults[0].fraction' must be in [0, 1] (got -0.1)");
  EXPECT_EQ(scenario_error("faults: [{kind: gps_loss, at_s: 2, end_s: 2}]\n", "f.yaml"),
            "f.yaml:1:43: 'faults[0].end_s' must be > at_s 2 (got 2)");
  EXPECT_EQ(scenario_error("faults: [{kind: gps_jump}]\n", "f.yaml"),
            "f.yaml:1:10: missing key 'faults[0].offset_W_m'");
  EXPECT_EQ(scenario_error("faults: [{kind: imu_stuck, rotor: 1}]\n", "f.yaml"),
            "f.yaml:1:28: unknown key 'rotor' in 'faults[0]'; did you mean 'at_s'?");
}

TEST(FaultSpec, WithSeveralVehiclesEachFaultNamesOne) {
  const std::string two = "vehicles:\n  - {name: a, initial: {p_W_m: [0, 0, 1]}}\n  - {name: b, initial: {p_W_m: [3, 0, 1]}}\n";
  EXPECT_EQ(scenario_error(two + "faults: [{kind: imu_stuck}]\n", "f.yaml"),
            "f.yaml:4:10: 'faults[0]' needs a 'vehicle' with several vehicles");
  EXPECT_EQ(scenario_error(two + "faults: [{kind: imu_stuck, vehicle: bb}]\n", "f.yaml"),
            "f.yaml:4:37: no vehicle named 'bb'; did you mean 'b'?");
  const Scenario s = parse_scenario(two + "faults: [{kind: imu_stuck, vehicle: b}]\n", "f.yaml");
  EXPECT_EQ(s.model->config.faults[0].vehicle, 1);
  EXPECT_TRUE(s.model->vehicles[0].faults.empty());
  EXPECT_EQ(s.model->vehicles[1].faults, std::vector<int>{0});
  EXPECT_EQ(scenario_error("faults: [{kind: imu_stuck, vehicle: a}]\n", "f.yaml"),
            "f.yaml:1:37: 'faults[0].vehicle' names a vehicle, but the scenario has only one");
}

TEST(FaultRun, TelemetryHasAColumnPerFaultAndTheSummaryListsWhenItBegan) {
  const std::filesystem::path out = test::scratch_dir("fault_run");
  const Scenario s = parse_scenario(kRotorOut, "rotor_out.yaml");
  const RunReport r = run_scenario(s, writing_to(out));
  std::istringstream telemetry(test::read_file(out / "telemetry.csv"));
  std::string header, line;
  std::getline(telemetry, header);
  EXPECT_EQ(header, std::string(telemetry_columns()) + ",fault_0");
  int before = 0, after = 0;
  while (std::getline(telemetry, line)) {
    const double t_s = std::stod(line.substr(0, line.find(',')));
    const char flag = line.back();
    EXPECT_EQ(flag, t_s > 1.0 ? '1' : '0') << line;
    ++(t_s > 1.0 ? after : before);
  }
  EXPECT_EQ(before, 1001);  // t = 0 .. 1 s: the row at 1 s is logged before the tick that begins it
  EXPECT_GT(after, 0);
  ASSERT_EQ(r.faults.size(), 1U);
  EXPECT_EQ(r.faults[0].label, "rotor 3 stopped");
  EXPECT_EQ(r.faults[0].state.began_s, 1.0);
  const std::string summary = test::read_file(out / "summary.json");
  EXPECT_NE(summary.find(R"("faults": [
    {
      "column": "fault_0",
      "kind": "rotor_stop",
      "label": "rotor 3 stopped",
      "vehicle": "vehicle",
      "began_s": 1.0,
      "ended_s": null
    }
  ])"),
            std::string::npos)
      << summary;
}

TEST(FaultRun, AScenarioWithoutFaultsWritesTheColumnsItAlwaysHad) {
  const std::filesystem::path out = test::scratch_dir("no_fault_run");
  const Scenario s = parse_scenario("duration_s: 0.01\n", "plain.yaml");
  const RunReport r = run_scenario(s, writing_to(out));
  const std::string telemetry = test::read_file(out / "telemetry.csv");
  EXPECT_EQ(telemetry.substr(0, telemetry.find('\n')), telemetry_columns());
  EXPECT_EQ(test::read_file(out / "summary.json").find("\"faults\""), std::string::npos);
  EXPECT_TRUE(r.faults.empty());
}

// The result of the scenario's only expectation.
ExpectationResult judged(const std::string& yaml) {
  const RunReport r = run_scenario(parse_scenario(yaml, "judged.yaml"), {});
  EXPECT_EQ(r.expectations.size(), 1U);
  return r.expectations.at(0);
}

TEST(FailsafeExpectations, APdThatLosesARotorFallsAndIsJudgedOnWhereAndHowFast) {
  // Rotor 3 (-x) stops: the PD pitches over and falls 2 m, hitting the ground fast and
  // away from the fault point.
  const ExpectationResult soft =
      judged(std::string(kRotorOut) + "expectations:\n  - landed: {within_m: 50, max_vertical_speed_m_s: 1.5}\n");
  EXPECT_FALSE(soft.passed) << soft.detail;
  EXPECT_NE(soft.detail.find("touched down at "), std::string::npos) << soft.detail;
  const ExpectationResult anywhere = judged(std::string(kRotorOut) + "expectations:\n  - landed: {within_m: 50}\n");
  EXPECT_TRUE(anywhere.passed) << anywhere.detail;
  EXPECT_GT(anywhere.measured, 0.1);  // it did not come down where it was
  const ExpectationResult floor =
      judged(std::string(kRotorOut) + "expectations:\n  - min_altitude: {min_m: 1.99, before_s: 1}\n");
  EXPECT_TRUE(floor.passed) << floor.detail;
  const ExpectationResult after =
      judged(std::string(kRotorOut) + "expectations:\n  - min_altitude: {min_m: 0.5, after_s: 1}\n");
  EXPECT_FALSE(after.passed) << after.detail;
  const ExpectationResult tight = judged(std::string(kRotorOut) + "expectations:\n  - no_fly_away: {max_m: 0.01}\n");
  EXPECT_FALSE(tight.passed) << tight.detail;
  EXPECT_GE(tight.measured, anywhere.measured);  // it went farther than where it touched down
}

TEST(FailsafeExpectations, AHoverThatNeverTouchesDownHasNotLanded) {
  const ExpectationResult r = judged(
      "duration_s: 1\ninitial: {p_W_m: [0, 0, 1]}\nreference: {type: axes, z: 1}\n"
      "faults: [{kind: imu_stuck, at_s: 0.5}]\nexpectations:\n  - landed: {within_m: 1}\n");
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.detail, "no touchdown on the ground in the window");
}

TEST(FailsafeExpectations, MeasuredFromTheFaultNeedAFault) {
  EXPECT_EQ(scenario_error("expectations: [{no_fly_away: {max_m: 3}}]\n", "f.yaml"),
            "f.yaml:1:30: no_fly_away needs a fault of its vehicle (`faults:`), where it is measured from");
  EXPECT_EQ(scenario_error("expectations: [{landed: {within_m: 3, p_W_m: [1, 2]}}]\n", "f.yaml"),
            "f.yaml:1:46: 'expectations[0].landed.p_W_m' must be 3 numbers, x, y, z (got 2)");
}

}  // namespace
}  // namespace quadsim
