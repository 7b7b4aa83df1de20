#pragma once
// --allow-large-output, for every command that streams outputs (run, check, sweep): a run
// whose outputs would not fit is refused before it starts (require_output_space), unless
// the flag says to go on.

#include <CLI/CLI.hpp>
#include <span>

#include "quadsim/world/output_file.hpp"

namespace quadsim {

void add_allow_large_output(CLI::App& command, bool& allow);

// require_output_space unless `allowed`; its OutputError names the flag.
void require_space(std::span<const PlannedOutput> planned, bool allowed);

}  // namespace quadsim
