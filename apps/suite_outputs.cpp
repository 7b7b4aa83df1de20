#include "apps/suite_outputs.hpp"

#include <algorithm>
#include <iomanip>

namespace quadsim {

namespace fs = std::filesystem;

void print_suite_table(std::ostream& out, const std::vector<SuiteEntry>& entries, const Shard& shard) {
  std::size_t name_width = 8;
  for (const SuiteEntry& e : entries) name_width = std::max(name_width, e.file.string().size());
  out << std::left << std::setw(12) << "RESULT" << std::setw(static_cast<int>(name_width) + 2) << "SCENARIO"
      << std::setw(14) << "EXPECTATIONS"
      << "DETAIL\n";
  std::size_t passed = 0;
  for (const SuiteEntry& e : entries) {
    const std::string word = result_word(e);
    passed += word == "PASS" ? 1 : 0;
    std::string counts = "-";
    if (e.report) {
      const auto& x = e.report->expectations;
      counts = std::to_string(std::count_if(x.begin(), x.end(), [](const auto& r) { return r.passed; })) + "/" +
               std::to_string(x.size());
    }
    out << std::setw(12) << word << std::setw(static_cast<int>(name_width) + 2) << e.file.string() << std::setw(14)
        << counts << first_problem(e) << '\n';
  }
  out << passed << " of " << entries.size() << " scenarios passed" << (shard.count > 1 ? " (" + shard.title() + ")" : "")
      << '\n';
}

std::vector<fs::path> shard_files(const std::vector<fs::path>& files, const Shard& shard) {
  std::vector<fs::path> mine;
  for (std::size_t k = 0; k < files.size(); ++k) {
    if (shard.owns(k)) mine.push_back(files[k]);
  }
  return mine;
}

}  // namespace quadsim
