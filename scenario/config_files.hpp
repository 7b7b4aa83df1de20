#pragma once
// The files a scenario refers to: controller configs, rule tables, references and camera
// presets (formats in docs/controllers.md and docs/render.md). Each is read through the
// one schema reader, so that every error is a ScenarioError at file:line:column.

#include <filesystem>
#include <string>
#include <vector>

#include "quadsim/controllers/fuzzy_controller.hpp"
#include "quadsim/controllers/pd.hpp"
#include "quadsim/controllers/reference.hpp"
#include "quadsim/engine/input.hpp"
#include "quadsim/models/wind.hpp"
#include "quadsim/render/camera.hpp"
#include "quadsim/scenario/error.hpp"

namespace quadsim {

// A PD design (assets/rules/pd.yaml): the loops' poles and filters, and the limits.
PdDesign load_pd_design(const std::filesystem::path& file);

// A T-S fuzzy controller (assets/rules/fuzzy.yaml) with its rule tables (CSV, named
// relative to the file); the believed airframe's mass becomes the controller's model.
FuzzyConfig load_fuzzy_config(const std::filesystem::path& file, const AirframeParams& believed, double gravity_m_s2);

// A two-input rule table (assets/rules/*.csv):
//   # comment lines and blank lines are ignored
//   e_z\z_dot,PB,PM,PS,Z,NS,NM,NB      <- header: a label, then one rate term per column
//   PB,80,80,80,80,80,80,80            <- an error term, then one consequent per column
// Columns and rows may come in any order (the paper's Table 1 runs PB..NB); every pair of
// terms must appear exactly once. Errors are at the field's line and column.
std::vector<FuzzyRule> load_rule_table(const std::filesystem::path& file, const FuzzyInput& error_input,
                                       const FuzzyInput& rate_input);

// A wind table (world.wind.table.file, docs/scenarios.md):
//   # comment lines and blank lines are ignored
//   t,wx,wy,wz                         <- the header, as written
//   0,0,0,0                            <- t [s], then the wind in the world frame [m/s]
// Times strictly increase; errors are at the field's line and column.
std::vector<WindRow> load_wind_table(const std::filesystem::path& file);

// A rotor-speed table (an open_loop controller's rotor_speeds_rad_s: {file: CSV}, and what
// `quadsim run --export-inputs` writes), the same way with the header t,w1,w2,w3,w4:
// t [s], then rotor i's speed [rad/s], >= 0.
RotorSpeedTable load_rotor_speed_table(const std::filesystem::path& file);

// A reference (the `reference:` format of docs/scenarios.md) on its own, from a file or
// from YAML text that `source` names in messages.
ReferenceSpec load_reference(const std::filesystem::path& file);
ReferenceSpec parse_reference(const std::string& yaml, const std::filesystem::path& source);

// A camera preset (assets/cameras/*.yaml, docs/render.md).
CameraSpec load_camera_preset(const std::filesystem::path& file);

}  // namespace quadsim
