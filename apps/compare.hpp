#pragma once
// `quadsim compare`: one scenario on both backends (Bullet and RK4 of Newton-Euler) with
// the same force model, motor, sensors and controller, at the scenario's physics rate
// and at twice it. Prints the deviation table and the convergence ratio, and writes
// deviation.csv, deviation.png and compare.json.

#include <filesystem>
#include <ostream>

#include "engine/scenario.hpp"

namespace quadsim {

// Returns the exit code: 0, or 3 if either backend diverged. Throws OutputError or
// PlotError for outputs that cannot be written.
int compare_command(const Scenario& scenario, const std::filesystem::path& out_dir, bool plots, std::ostream& out);

}  // namespace quadsim
