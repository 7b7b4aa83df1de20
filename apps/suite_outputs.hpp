#pragma once
// What `quadsim check` and `quadsim-mpi check` share: loading the suite (every file first)
// and its table.

#include <filesystem>
#include <optional>
#include <ostream>
#include <vector>

#include "quadsim/scenario/batch/shard.hpp"
#include "quadsim/scenario/batch/suite.hpp"

namespace quadsim {

// Loads every file first, so that one bad file stops the suite before anything runs (its
// message on stderr; then none). With unique_names, two scenarios of one name are an
// error (their outputs would collide under --out).
std::optional<std::vector<Scenario>> load_suite(const std::vector<std::filesystem::path>& files,
                                                const LoadOptions& options, bool unique_names);

// One line per scenario: result, name, expectations passed, and the first problem; then
// the count passed.
void print_suite_table(std::ostream& out, const std::vector<SuiteEntry>& entries);

// The files shard I of N runs: the k-th file of the sorted list if k mod N = I.
std::vector<std::filesystem::path> shard_files(const std::vector<std::filesystem::path>& files, const Shard& shard);

}  // namespace quadsim
