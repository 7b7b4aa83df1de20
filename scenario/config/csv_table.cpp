#include "quadsim/scenario/config/detail/csv_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "quadsim/scenario/config/detail/schema.hpp"

namespace quadsim::csv {

namespace {

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// A field in double quotes (RFC 4180: "" is a quote, a comma is text), from row[i] = '"';
// what follows it up to the next comma is ignored. Moves i past the field.
std::string quoted_field(std::string_view row, std::size_t& i) {
  std::string text;
  for (++i; i < row.size(); ++i) {
    if (row[i] != '"') {
      text += row[i];
    } else if (i + 1 < row.size() && row[i + 1] == '"') {
      text += '"';
      ++i;
    } else {
      break;
    }
  }
  i = std::min(row.find(',', i), row.size());
  return text;
}

}  // namespace

std::vector<Field> split_row(std::string_view row) {
  std::vector<Field> fields;
  std::size_t i = 0;
  while (true) {
    while (i < row.size() && blank(row[i])) ++i;
    const int column = static_cast<int>(i) + 1;
    if (i < row.size() && row[i] == '"') {
      fields.push_back({quoted_field(row, i), column});
    } else {
      const std::size_t end = std::min(row.find(',', i), row.size());
      std::size_t last = end;
      while (last > i && blank(row[last - 1])) --last;
      fields.push_back({std::string(row.substr(i, last - i)), column});
      i = end;
    }
    if (i >= row.size()) return fields;
    ++i;  // the comma
  }
}

Table::Table(std::filesystem::path file, std::string noun) : file_(std::move(file)) {
  const std::string text = schema::Document::read(file_, noun);
  std::size_t begin = 0;
  for (int n = 1; begin < text.size(); ++n) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    Line line{n, split_row(std::string_view(text).substr(begin, end - begin))};
    begin = end + 1;
    const bool blank = line.fields.size() == 1 && line.fields[0].text.empty();
    if (!blank && line.fields[0].text.rfind('#', 0) != 0) lines_.push_back(std::move(line));
  }
  if (lines_.empty()) fail(0, 0, "empty " + noun);
}

void Table::fail(int line, int column, const std::string& what) const {
  throw ScenarioError({file_.string(), line, column, "", what});
}

double Table::number(const Line& line, const Field& f) const {
  double v = 0.0;
  const char* end = f.text.data() + f.text.size();
  const auto [ptr, ec] = std::from_chars(f.text.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) {
    fail(line.number, f.column, schema::in_quotes(f.text) + " is not a finite number");
  }
  return v;
}

void Table::require_fields(std::size_t count) const {
  for (const Line& l : lines_) {
    if (l.fields.size() != count) {
      fail(l.number, 1, "expected " + std::to_string(count) + " fields, got " + std::to_string(l.fields.size()));
    }
  }
}

}  // namespace quadsim::csv
