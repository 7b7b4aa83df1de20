#include "controllers/rule_table.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace quadsim {

namespace {

struct Line {
  int number;
  std::vector<std::string> fields;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<Line> read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open rule table");
  std::vector<Line> lines;
  std::string text;
  for (int n = 1; std::getline(in, text); ++n) {
    const std::string t = trim(text);
    if (t.empty() || t.front() == '#') continue;
    Line line{n, {}};
    std::stringstream ss(t);
    for (std::string field; std::getline(ss, field, ',');) line.fields.push_back(trim(field));
    if (t.back() == ',') line.fields.emplace_back();
    lines.push_back(std::move(line));
  }
  return lines;
}

class TableError {
 public:
  explicit TableError(const std::filesystem::path& path) : path_(path.string()) {}
  [[noreturn]] void at(int line, const std::string& what) const {
    throw std::runtime_error(path_ + ":" + std::to_string(line) + ": " + what);
  }
  [[noreturn]] void file(const std::string& what) const { throw std::runtime_error(path_ + ": " + what); }

 private:
  std::string path_;
};

std::size_t term_index(const FuzzyInput& input, const std::string& name, const TableError& err, int line) {
  const std::size_t i = find_term(input, name);
  if (i == input.terms.size()) err.at(line, "unknown term '" + name + "'");
  return i;
}

double parse_consequent(const std::string& field, const TableError& err, int line) {
  double v = 0.0;
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) err.at(line, "'" + field + "' is not a finite number");
  return v;
}

}  // namespace

std::vector<FuzzyRule> load_rule_table(const std::filesystem::path& path, const FuzzyInput& error_input,
                                       const FuzzyInput& rate_input) {
  const TableError err(path);
  const std::vector<Line> lines = read_csv(path);
  if (lines.empty()) err.file("empty rule table");
  const std::size_t n_fields = rate_input.terms.size() + 1;
  for (const Line& l : lines)
    if (l.fields.size() != n_fields)
      err.at(l.number, "expected " + std::to_string(n_fields) + " fields, got " + std::to_string(l.fields.size()));

  const Line& header = lines.front();
  std::vector<std::size_t> rate_of_column;
  for (std::size_t c = 1; c < n_fields; ++c) {
    const std::size_t j = term_index(rate_input, header.fields[c], err, header.number);
    for (std::size_t seen : rate_of_column)
      if (seen == j) err.at(header.number, "duplicate term '" + header.fields[c] + "'");
    rate_of_column.push_back(j);
  }

  std::vector<bool> row_seen(error_input.terms.size(), false);
  std::vector<FuzzyRule> rules;
  for (std::size_t r = 1; r < lines.size(); ++r) {
    const Line& l = lines[r];
    const std::size_t i = term_index(error_input, l.fields[0], err, l.number);
    if (row_seen[i]) err.at(l.number, "duplicate term '" + l.fields[0] + "'");
    row_seen[i] = true;
    for (std::size_t c = 1; c < n_fields; ++c)
      rules.push_back({{i, rate_of_column[c - 1]}, parse_consequent(l.fields[c], err, l.number)});
  }
  for (std::size_t i = 0; i < row_seen.size(); ++i)
    if (!row_seen[i]) err.file("missing row for error term '" + error_input.terms[i].name + "'");
  return rules;
}

}  // namespace quadsim
