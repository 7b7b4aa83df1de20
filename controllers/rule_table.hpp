#pragma once
// Two-input rule tables as CSV files (assets/rules/*.csv). Format:
//   # comment lines and blank lines are ignored
//   e_z\z_dot,PB,PM,PS,Z,NS,NM,NB      <- header: a label, then one rate term per column
//   PB,80,80,80,80,80,80,80            <- an error term, then one consequent per column
//   ...
// Columns and rows may come in any order (the paper's Table 1 runs PB..NB); every pair
// of terms must appear exactly once. Errors are std::runtime_error with messages of the
// form "<file>:<line>: <what>", e.g. "assets/rules/z.csv:4: unknown term 'PX'".

#include <filesystem>
#include <vector>

#include "controllers/fuzzy.hpp"

namespace quadsim {

// Rules (error term, rate term) -> consequent, with term indices into the two inputs.
std::vector<FuzzyRule> load_rule_table(const std::filesystem::path& csv_path, const FuzzyInput& error_input,
                                       const FuzzyInput& rate_input);

}  // namespace quadsim
