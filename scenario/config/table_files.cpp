// Tables of timed rows as CSV (the format in scenario/config/config_files.hpp).

#include <algorithm>
#include <string_view>

#include "quadsim/scenario/config/config_files.hpp"
#include "quadsim/scenario/config/detail/csv_table.hpp"
#include "quadsim/scenario/config/detail/schema.hpp"

namespace quadsim {

TimedTable load_timed_table(const std::filesystem::path& file, std::string_view header, Range values) {
  std::vector<std::string_view> names;
  for (std::size_t at = 0; at <= header.size();) {
    const std::size_t comma = std::min(header.find(',', at), header.size());
    names.push_back(header.substr(at, comma - at));
    at = comma + 1;
  }
  const csv::Table table(file, "table");
  table.require_fields(names.size());
  const csv::Line& head = table.lines().front();
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (head.fields[c].text != names[c]) {
      table.fail(head.number, head.fields[c].column,
                 "expected the header " + std::string(header) + ", got " + schema::in_quotes(head.fields[c].text));
    }
  }
  TimedTable out;
  out.file = file;
  for (std::size_t r = 1; r < table.lines().size(); ++r) {
    const csv::Line& l = table.lines()[r];
    std::vector<double> row;
    for (const csv::Field& f : l.fields) row.push_back(table.number(l, f));
    if (!out.rows.empty() && !(row[0] > out.rows.back()[0])) table.fail(l.number, l.fields[0].column, "times must increase");
    for (std::size_t c = 1; c < row.size(); ++c) {
      if (!values.contains(row[c])) {
        table.fail(l.number, l.fields[c].column, "must be " + values.describe() + " (got " + l.fields[c].text + ")");
      }
    }
    out.rows.push_back(std::move(row));
  }
  if (out.rows.empty()) table.fail(head.number, 1, "no rows after the header");
  return out;
}

RotorSpeedTable load_rotor_speed_table(const std::filesystem::path& file) {
  std::vector<RotorSpeedRow> rows;
  for (const std::vector<double>& r : load_timed_table(file, "t,w1,w2,w3,w4", kNonNegative).rows) {
    rows.push_back({r[0], RotorVector(r[1], r[2], r[3], r[4])});
  }
  return RotorSpeedTable(std::move(rows));
}

}  // namespace quadsim
