// Load a scenario file, run it, and print its expectations: the command line's `quadsim
// run`, as a library user writes it.
//
//   ./run_scenario [SCENARIO.yaml]   (default: the installed assets/scenarios/hover.yaml)
//   exit code: 0 every expectation holds, 1 one does not, 2 a bad file.

#include <cstdio>
#include <quadsim/scenario/run/run.hpp>
#include <quadsim/world/assets.hpp>

int main(int argc, char** argv) {
  using namespace quadsim;
  try {
    const Scenario scenario = load_scenario(argc > 1 ? argv[1] : asset_path("scenarios/hover.yaml"));
    const RunReport report = run_scenario(scenario, {});
    std::printf("%s: %s after %.2f s of flight\n", report.name.c_str(), name_of(report.outcome).data(),
                report.sim_time_s);
    for (const ExpectationResult& e : report.expectations) {
      std::printf("  %s  %s: %s\n", e.passed ? "PASS" : "FAIL", e.label.c_str(), e.detail.c_str());
    }
    return report.outcome == Outcome::ok ? 0 : 1;
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "%s\n", e.what());  // file:line:column: message
    return 2;
  }
}
