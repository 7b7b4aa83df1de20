// Your controller through quadsim's scenario tests: registers the PID of pid.hpp as the
// controller type "pid", flies every scenario given with it (each vehicle's controller
// replaced by a pid, unless the file already names one with its own parameters), runs
// them as a suite, prints a line per scenario and writes JUnit for CI.
//
//   ./custom_controller [--junit FILE] [--out DIR] [-j N] SCENARIO_OR_FOLDER...
//   (--out: each scenario's telemetry.csv and summary.json in DIR/NAME)
//   exit code: 0 every expectation holds, 1 one does not (or a run diverged), 2 a bad file.

#include <cstdio>
#include <cstring>
#include <quadsim/scenario/batch/suite.hpp>
#include <string>
#include <vector>

#include "pid.hpp"

namespace {

using namespace quadsim;

// The scenario with every vehicle flown by the pid: a typed edit of its spec.
Scenario with_pid(const std::filesystem::path& file) {
  ScenarioSpec spec = read_scenario_spec(file);
  for (std::size_t v = 0; v < spec.vehicles.size(); ++v) {
    if (spec.vehicles[v].controller.type == "pid") continue;  // its own parameters stand
    const std::string at = spec.listed ? "vehicles[" + std::to_string(v) + "]." : "";
    set_value(spec, at + "controller.type", std::string("pid"), "custom_controller");
  }
  return compile(spec);
}

}  // namespace

int main(int argc, char** argv) {
  std::optional<std::filesystem::path> junit, out_dir;
  int jobs = 1;
  std::vector<std::filesystem::path> paths;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--junit") && i + 1 < argc) {
      junit = argv[++i];
    } else if (!std::strcmp(argv[i], "--out") && i + 1 < argc) {
      out_dir = argv[++i];
    } else if (!std::strcmp(argv[i], "-j") && i + 1 < argc) {
      jobs = std::max(1, std::atoi(argv[++i]));
    } else {
      paths.emplace_back(argv[i]);
    }
  }
  if (paths.empty()) {
    std::fprintf(stderr, "usage: custom_controller [--junit FILE] [--out DIR] [-j N] SCENARIO_OR_FOLDER...\n");
    return 2;
  }
  register_controller<example::PidParams>(
      "pid", [](const example::PidParams& p, const ControllerContext& c) { return std::make_unique<example::Pid>(p, c); },
      "a cascaded PID with integral action (examples/custom_controller)");
  std::vector<std::filesystem::path> files = collect_scenario_files(paths);
  std::vector<Scenario> scenarios;
  try {
    for (const std::filesystem::path& f : files) scenarios.push_back(with_pid(f));
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "%s\n", e.what());  // file:line:column: message
    return 2;
  }
  const std::vector<SuiteEntry> entries = run_suite(scenarios, {.jobs = jobs, .out_dir = out_dir});
  int passed = 0;
  for (const SuiteEntry& e : entries) {
    passed += result_word(e) == "PASS";
    std::printf("%-5s %s%s%s\n", result_word(e).c_str(), e.file.string().c_str(), first_problem(e).empty() ? "" : ": ",
                first_problem(e).c_str());
  }
  std::printf("%d of %zu scenarios passed with the pid\n", passed, entries.size());
  try {
    if (junit) write_junit(*junit, entries);
  } catch (const OutputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return suite_exit_code(entries);
}
