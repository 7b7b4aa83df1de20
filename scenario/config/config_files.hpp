#pragma once
// The files a scenario refers to: controller configs, rule tables, tables of timed rows,
// and references (formats in docs/controllers.md and docs/scenarios.md; camera presets:
// scenario/video/camera_preset.hpp). Each is read through the one schema reader, so that every error is a
// ScenarioError at file:line:column.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "quadsim/controllers/fuzzy_controller.hpp"
#include "quadsim/controllers/pd.hpp"
#include "quadsim/controllers/reference.hpp"
#include "quadsim/engine/input.hpp"
#include "quadsim/fields/fields.hpp"
#include "quadsim/scenario/config/error.hpp"

namespace quadsim {

struct FuzzyDesign;  // scenario/config/spec.hpp

// A PD design (assets/rules/pd.yaml): the loops' poles and filters, and the limits.
PdDesign load_pd_design(const std::filesystem::path& file);

// A T-S fuzzy controller's config (assets/rules/fuzzy.yaml), as written, checked with its
// rule tables (CSV, named relative to the file).
FuzzyDesign load_fuzzy_design(const std::filesystem::path& file);
// The controller of a design: its inputs' terms, its rule tables read; the believed
// airframe's mass becomes the controller's model. Throws ConfigError naming a field
// relative to the design, ScenarioError for a bad rule table.
FuzzyConfig fuzzy_config(const FuzzyDesign& design, const AirframeParams& believed, double gravity_m_s2);
FuzzyConfig load_fuzzy_config(const std::filesystem::path& file, const AirframeParams& believed, double gravity_m_s2);

// A two-input rule table (assets/rules/*.csv):
//   # comment lines and blank lines are ignored
//   e_z\z_dot,PB,PM,PS,Z,NS,NM,NB      <- header: a label, then one rate term per column
//   PB,80,80,80,80,80,80,80            <- an error term, then one consequent per column
// Columns and rows may come in any order (the paper's Table 1 runs PB..NB); every pair of
// terms must appear exactly once. Errors are at the field's line and column.
std::vector<FuzzyRule> load_rule_table(const std::filesystem::path& file, const FuzzyInput& error_input,
                                       const FuzzyInput& rate_input);

// A table of timed rows as CSV (a wind table, world.wind.table_W_m_s.file; a rotor-speed table,
// an open_loop controller's, and what `quadsim run --export-inputs` writes):
//   # comment lines and blank lines are ignored
//   t,wx,wy,wz                         <- the header, as given
//   0,0,0,0                            <- t [s], then the values
// Times strictly increase and every value is in `values`; errors are at the field's line
// and column.
TimedTable load_timed_table(const std::filesystem::path& file, std::string_view header, Range values = kAny);

// A rotor-speed table: header t,w1,w2,w3,w4; t [s], then rotor i's speed [rad/s], >= 0.
RotorSpeedTable load_rotor_speed_table(const std::filesystem::path& file);

// A reference (the `reference:` format of docs/scenarios.md) on its own, from a file or
// from YAML text that `source` names in messages.
ReferenceSpec load_reference(const std::filesystem::path& file);
ReferenceSpec parse_reference(const std::string& yaml, const std::filesystem::path& source);

}  // namespace quadsim
