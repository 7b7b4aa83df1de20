#pragma once
// Scenario files (YAML, docs/scenarios.md): everything one run needs, i.e. the world and
// vehicle, who flies it, what it should follow, for how long, and what must hold
// afterwards (expectations). A file is read as a spec (scenario/config/spec.hpp), then compiled:
// the whole spec, and the model built from it, are validated before anything runs, so
// that a bad file fails with one "file:line:column: message" (a ScenarioError). compile()
// is the only way to a runnable Scenario: the validated, immutable model (meshes loaded),
// the pilots with their controllers compiled, the expectations.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "quadsim/controllers/reference.hpp"
#include "quadsim/engine/input.hpp"
#include "quadsim/engine/sim.hpp"
#include "quadsim/scenario/config/controller_registry.hpp"
#include "quadsim/scenario/config/error.hpp"
#include "quadsim/scenario/config/expectations.hpp"
#include "quadsim/scenario/config/kinds.hpp"
#include "quadsim/scenario/config/spec.hpp"

namespace quadsim {

// Who flies one vehicle: its controller, compiled, and the set point it follows.
struct Pilot {
  std::string controller;                          // its type's name ("pd")
  std::string controller_display;                  // its type's display name ("PD"): videos and plots
  std::shared_ptr<const ControllerDesign> design;  // what every run's controller starts from
  ReferenceSpec reference;                         // default: hold the initial position and yaw
};

struct Scenario {
  std::shared_ptr<const ScenarioSpec> spec;  // what it was compiled from
  std::filesystem::path file;
  std::string name;                       // default: the file's stem
  double duration_s = 10.0;               // [s]
  int telemetry_decimation = 1;           // log every n-th physics tick (and t = 0) [ticks]
  std::shared_ptr<const SimModel> model;  // the world, vehicles, rates, sensors, seed
  std::vector<Pilot> pilots;              // one per vehicle
  std::vector<Expectation> expectations;
};

// The spec checked whole (every range, every field against the others, the controllers,
// the model the engine builds from it) and made runnable. Throws ScenarioError at the
// position of the field at fault.
Scenario compile(const ScenarioSpec& spec);

// Reads, overrides and compiles a scenario file. Throws ScenarioError.
Scenario load_scenario(const std::filesystem::path& file, const LoadOptions& options = {});

// The same, from YAML text; `file` names it in messages and anchors its relative paths.
Scenario parse_scenario(const std::string& yaml, const std::filesystem::path& file, const LoadOptions& options = {});

// The scenario as it was compiled, as a YAML file that reads the same from any folder
// (scenario_yaml of its spec).
std::string resolved_scenario_yaml(const Scenario& scenario);

// The numbers the scenario holds at a key path, defaults included (numbers_at of its spec).
std::vector<double> numbers_at(const Scenario& scenario, const std::string& key_path);

// Fresh inputs for a run, one per vehicle: each controller with its own state, driven by
// its reference, or the open-loop table. `seed` is the run's (default: the scenario's).
std::vector<InputSource> make_inputs(const Scenario& scenario, std::optional<std::uint64_t> seed = std::nullopt);

// The set point vehicle v's logged rows will carry at the run's last logged tick, had it
// run its whole duration (what the step metrics measure against; open loop: none).
Reference final_reference(const Scenario& scenario, int vehicle);

// The set point at t = 0, which the row logged at t = 0 carries (open loop: none).
Reference initial_reference(const Scenario& scenario, int vehicle);

}  // namespace quadsim
