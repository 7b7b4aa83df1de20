#pragma once
// What `quadsim check` and `quadsim-mpi check` share: the suite's table and its shard's
// files.

#include <filesystem>
#include <optional>
#include <ostream>
#include <vector>

#include "quadsim/scenario/batch/shard.hpp"
#include "quadsim/scenario/batch/suite.hpp"

namespace quadsim {

// One line per scenario: result, name, expectations passed, and the first problem; then
// the count passed (and the shard's title, when sharded).
void print_suite_table(std::ostream& out, const std::vector<SuiteEntry>& entries, const Shard& shard);

// The files shard I of N runs: the k-th file of the sorted list if k mod N = I.
std::vector<std::filesystem::path> shard_files(const std::vector<std::filesystem::path>& files, const Shard& shard);

}  // namespace quadsim
