#pragma once
// `quadsim compare`: the scenario layer's backend comparison (scenario/run/comparison.hpp),
// its deviation table on the console, and deviation.png.

#include <filesystem>
#include <optional>
#include <ostream>

#include "quadsim/scenario/config/scenario.hpp"
#include "quadsim/scenario/run/trajectory.hpp"

namespace quadsim {

// Returns the exit code: 0, or 3 if either backend diverged. Throws OutputError or
// PlotError for outputs that cannot be written.
int compare_command(const Scenario& scenario, const std::filesystem::path& out_dir, bool plots, std::ostream& out);

// `quadsim compare --against`: the same table, files and plot for the scenario against a
// trajectory. Returns 0, 1 if the position's maximum deviation exceeds tolerance_m, or
// 3 if the run diverged.
int compare_against_command(const Scenario& scenario, const Trajectory& trajectory,
                            const std::filesystem::path& out_dir, bool plots, std::optional<double> tolerance_m,
                            std::ostream& out);

}  // namespace quadsim
