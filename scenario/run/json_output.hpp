#pragma once
// JSON outputs (summary.json, compare.json, report.json, sweeps) through one library,
// nlohmann-json, with the members in the order written and two-space indentation.
// Non-finite numbers (an unreached metric is +inf) are written as null.

#include <filesystem>
#include <nlohmann/json.hpp>

namespace quadsim {

using Json = nlohmann::ordered_json;

// Writes `json` to `file` under a temporary name and renames it into place. Throws
// OutputError naming the file.
void write_json_file(const Json& json, const std::filesystem::path& file);

}  // namespace quadsim
