#include "quadsim/scenario/detail/csv_table.hpp"

#include <charconv>
#include <cmath>

#include "quadsim/scenario/detail/schema.hpp"

namespace quadsim::csv {

namespace {

std::vector<Field> split(std::string_view row) {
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

}  // namespace

Table::Table(std::filesystem::path file, std::string noun) : file_(std::move(file)) {
  const std::string text = schema::Document::read(file_, noun);
  std::size_t begin = 0;
  for (int n = 1; begin < text.size(); ++n) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    Line line{n, split(std::string_view(text).substr(begin, end - begin))};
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
