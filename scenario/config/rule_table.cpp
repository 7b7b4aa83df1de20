// Two-input rule tables as CSV (format in scenario/config/config_files.hpp).

#include <algorithm>
#include <string>

#include "quadsim/scenario/config/config_files.hpp"
#include "quadsim/scenario/config/detail/csv_table.hpp"
#include "quadsim/scenario/config/detail/schema.hpp"

namespace quadsim {

namespace {

std::size_t term_index(const FuzzyInput& input, const csv::Field& f, const csv::Table& table, int line) {
  const std::size_t i = find_term(input, f.text);
  if (i == input.terms.size()) table.fail(line, f.column, "unknown term " + schema::in_quotes(f.text));
  return i;
}

}  // namespace

std::vector<FuzzyRule> load_rule_table(const std::filesystem::path& file, const FuzzyInput& error_input,
                                       const FuzzyInput& rate_input) {
  const csv::Table table(file, "rule table");
  const std::vector<csv::Line>& lines = table.lines();
  const std::size_t n_fields = rate_input.terms.size() + 1;
  table.require_fields(n_fields);
  const csv::Line& header = lines.front();
  std::vector<std::size_t> rate_of_column;
  for (std::size_t c = 1; c < n_fields; ++c) {
    const std::size_t j = term_index(rate_input, header.fields[c], table, header.number);
    if (std::find(rate_of_column.begin(), rate_of_column.end(), j) != rate_of_column.end()) {
      table.fail(header.number, header.fields[c].column, "duplicate term " + schema::in_quotes(header.fields[c].text));
    }
    rate_of_column.push_back(j);
  }
  std::vector<bool> row_seen(error_input.terms.size(), false);
  std::vector<FuzzyRule> rules;
  for (std::size_t r = 1; r < lines.size(); ++r) {
    const csv::Line& l = lines[r];
    const std::size_t i = term_index(error_input, l.fields[0], table, l.number);
    if (row_seen[i]) table.fail(l.number, l.fields[0].column, "duplicate term " + schema::in_quotes(l.fields[0].text));
    row_seen[i] = true;
    for (std::size_t c = 1; c < n_fields; ++c) {
      rules.push_back({{i, rate_of_column[c - 1]}, table.number(l, l.fields[c])});
    }
  }
  for (std::size_t i = 0; i < row_seen.size(); ++i) {
    if (!row_seen[i]) table.fail(0, 0, "missing row for error term " + schema::in_quotes(error_input.terms[i].name));
  }
  return rules;
}

}  // namespace quadsim
