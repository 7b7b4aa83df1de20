#pragma once
// Scenario-layer internal: the one JUnit XML writer, for `quadsim check` (a case per
// scenario) and `quadsim sweep` (a case per sample).

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace quadsim::detail {

struct JUnitCase {
  std::string classname, name, file;
  std::optional<double> time_s;  // none: no time attribute (sweeps: the same bytes every run)
  // At most one of each per case, as strict readers (the Ant schema) require.
  std::optional<std::pair<std::string, std::string>> failure;  // message, text
  std::optional<std::pair<std::string, std::string>> error;    // message, text
};

// <testsuites> holding one <testsuite> named `suite`. Throws OutputError naming the file.
void write_junit_file(const std::filesystem::path& file, const std::string& suite, const std::vector<JUnitCase>& cases);

}  // namespace quadsim::detail
