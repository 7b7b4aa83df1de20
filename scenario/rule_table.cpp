// Two-input rule tables as CSV (format in scenario/config_files.hpp).

#include <charconv>
#include <cmath>
#include <fstream>
#include <string>

#include "quadsim/scenario/config_files.hpp"
#include "quadsim/scenario/detail/schema.hpp"

namespace quadsim {

namespace {

struct Field {
  std::string text;
  int column;  // 1-based, of the field's first character
};

struct Line {
  int number;
  std::vector<Field> fields;
};

class TableReader {
 public:
  explicit TableReader(std::filesystem::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(int line, int column, const std::string& what) const {
    throw ScenarioError({file_.string(), line, column, "", what});
  }

  std::vector<Line> read() const {
    const std::string text = schema::Document::read(file_, "rule table");
    std::vector<Line> lines;
    std::size_t begin = 0;
    for (int n = 1; begin < text.size(); ++n) {
      std::size_t end = text.find('\n', begin);
      if (end == std::string::npos) end = text.size();
      Line line{n, split(std::string_view(text).substr(begin, end - begin))};
      begin = end + 1;
      const bool blank = line.fields.size() == 1 && line.fields[0].text.empty();
      if (!blank && line.fields[0].text.rfind('#', 0) != 0) lines.push_back(std::move(line));
    }
    if (lines.empty()) fail(0, 0, "empty rule table");
    return lines;
  }

 private:
  static std::vector<Field> split(std::string_view row) {
    std::vector<Field> fields;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = row.find(',', start);
      const std::string_view raw = row.substr(start, comma == std::string_view::npos ? row.npos : comma - start);
      const std::size_t b = raw.find_first_not_of(" \t\r");
      const std::string trimmed =
          b == std::string_view::npos ? "" : std::string(raw.substr(b, raw.find_last_not_of(" \t\r") - b + 1));
      fields.push_back({trimmed, static_cast<int>(start + (b == std::string_view::npos ? 0 : b)) + 1});
      if (comma == std::string_view::npos) return fields;
      start = comma + 1;
    }
  }

  std::filesystem::path file_;
};

std::size_t term_index(const FuzzyInput& input, const Field& f, const TableReader& table, int line) {
  const std::size_t i = find_term(input, f.text);
  if (i == input.terms.size()) table.fail(line, f.column, "unknown term " + schema::in_quotes(f.text));
  return i;
}

double consequent(const Field& f, const TableReader& table, int line) {
  double v = 0.0;
  const char* end = f.text.data() + f.text.size();
  const auto [ptr, ec] = std::from_chars(f.text.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) {
    table.fail(line, f.column, schema::in_quotes(f.text) + " is not a finite number");
  }
  return v;
}

}  // namespace

std::vector<FuzzyRule> load_rule_table(const std::filesystem::path& file, const FuzzyInput& error_input,
                                       const FuzzyInput& rate_input) {
  const TableReader table(file);
  const std::vector<Line> lines = table.read();
  const std::size_t n_fields = rate_input.terms.size() + 1;
  for (const Line& l : lines) {
    if (l.fields.size() != n_fields) {
      table.fail(l.number, 1,
                 "expected " + std::to_string(n_fields) + " fields, got " + std::to_string(l.fields.size()));
    }
  }
  const Line& header = lines.front();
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
    const Line& l = lines[r];
    const std::size_t i = term_index(error_input, l.fields[0], table, l.number);
    if (row_seen[i]) table.fail(l.number, l.fields[0].column, "duplicate term " + schema::in_quotes(l.fields[0].text));
    row_seen[i] = true;
    for (std::size_t c = 1; c < n_fields; ++c) {
      rules.push_back({{i, rate_of_column[c - 1]}, consequent(l.fields[c], table, l.number)});
    }
  }
  for (std::size_t i = 0; i < row_seen.size(); ++i) {
    if (!row_seen[i]) table.fail(0, 0, "missing row for error term " + schema::in_quotes(error_input.terms[i].name));
  }
  return rules;
}

}  // namespace quadsim
