#pragma once
// `quadsim compare`: the scenario layer's backend comparison (scenario/comparison.hpp),
// its deviation table on the console, and deviation.png.

#include <filesystem>
#include <ostream>

#include "quadsim/scenario/scenario.hpp"

namespace quadsim {

// Returns the exit code: 0, or 3 if either backend diverged. Throws OutputError or
// PlotError for outputs that cannot be written.
int compare_command(const Scenario& scenario, const std::filesystem::path& out_dir, bool plots, std::ostream& out);

}  // namespace quadsim
