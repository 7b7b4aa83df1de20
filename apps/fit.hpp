#pragma once
// `quadsim fit`: the scenario layer's fit of an airframe to a flight log
// (scenario/run/fit.hpp), its table of estimates and prediction errors on the console,
// and fit.png.

#include <filesystem>
#include <ostream>

#include "quadsim/scenario/run/fit.hpp"

namespace quadsim {

// Fits, writes the outputs and prints the report. Returns 0. Throws ScenarioError and
// identification::FitError (bad input), OutputError and PlotError.
int fit_command(const FitRequest& request, const std::filesystem::path& out_dir, bool plots, std::ostream& out);

}  // namespace quadsim
