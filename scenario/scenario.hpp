#pragma once
// Scenario files (YAML, docs/scenarios.md): everything one run needs, i.e. the world and
// vehicle, who flies it, what it should follow, for how long, and what must hold
// afterwards (expectations). Loading validates the whole file, and the model built from
// it, before anything runs, so that a bad file fails with one "file:line:column: message"
// (a ScenarioError). It returns the validated, immutable model (meshes loaded), and the
// pilots with their controller configs loaded: everything is read once.

#include <filesystem>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "quadsim/controllers/fuzzy_controller.hpp"
#include "quadsim/controllers/pd.hpp"
#include "quadsim/controllers/reference.hpp"
#include "quadsim/engine/input.hpp"
#include "quadsim/engine/sim.hpp"
#include "quadsim/scenario/error.hpp"
#include "quadsim/scenario/expectations.hpp"
#include "quadsim/scenario/kinds.hpp"

namespace quadsim {

// The controller of one vehicle, its config loaded and validated.
struct ControllerSpec {
  ControllerKind kind = ControllerKind::pd;
  std::filesystem::path config_file;  // the PD design or fuzzy config file read (pd, fuzzy); empty if inline
  // The controller's model mass is m (1 + mass_error) while the airframe keeps m: the
  // robustness runs' model error [-].
  double mass_error = 0.0;
  // What the controller runs on: gains from the believed airframe, the fuzzy rule bases,
  // or the open-loop table.
  std::variant<std::shared_ptr<const PdConfig>, std::shared_ptr<const FuzzyConfig>, RotorSpeedTable> law;
};

// Who flies one vehicle: its controller and, for a closed loop, the set point it follows.
struct Pilot {
  ControllerSpec controller;
  ReferenceSpec reference;  // default: hold the initial position and yaw
};

struct Scenario {
  std::filesystem::path file;
  std::string source_yaml;           // the file's text, as read
  std::vector<Override> overrides;   // applied to it as it was read
  std::string root_key;              // "" or the key of source_yaml that holds the scenario (LoadOptions)
  std::string name;                       // default: the file's stem
  double duration_s = 10.0;               // [s]
  int telemetry_decimation = 1;           // log every n-th physics tick (and t = 0) [ticks]
  std::shared_ptr<const SimModel> model;  // the world, vehicles, rates, sensors, seed
  std::vector<Pilot> pilots;              // one per vehicle
  std::vector<Expectation> expectations;
};

struct LoadOptions {
  // Values replaced before they are read, e.g. from the command line: validated like the
  // file's own, and an error in one names its origin.
  std::vector<Override> overrides;
  // Read the scenario from the value at this key of the text's top mapping (a sweep spec's
  // inline scenario), its messages at the file's lines; "" reads the whole text.
  std::string root_key = "";
};

// The scenario as it was read, as a YAML file that reads the same from any folder: its
// overrides applied, then `more` (validated like the others), and every file path
// absolute (schema::Document::resolved_yaml). Throws ScenarioError.
std::string resolved_scenario_yaml(const Scenario& scenario, const std::vector<Override>& more = {});

// The numbers the scenario read at a key path, defaults included: one for a number
// ("airframe.mass_kg"), each element for a list of numbers ("airframe.inertia_kg_m2"),
// none if the path names no number. Throws ScenarioError.
std::vector<double> numbers_at(const Scenario& scenario, const std::string& key_path);

// Reads and validates a scenario file. Throws ScenarioError.
Scenario load_scenario(const std::filesystem::path& file, const LoadOptions& options = {});

// The same, from YAML text; `file` names it in messages and anchors its relative paths.
Scenario parse_scenario(const std::string& yaml, const std::filesystem::path& file, const LoadOptions& options = {});

// Fresh inputs for a run, one per vehicle: each controller with its own state, driven by
// its reference, or the open-loop table.
std::vector<InputSource> make_inputs(const Scenario& scenario);

// The set point vehicle v's logged rows will carry at the run's last logged tick, had it
// run its whole duration (what the step metrics measure against; open loop: none).
Reference final_reference(const Scenario& scenario, int vehicle);

// The set point at t = 0, which the row logged at t = 0 carries (open loop: none).
Reference initial_reference(const Scenario& scenario, int vehicle);

}  // namespace quadsim
