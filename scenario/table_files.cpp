// Wind and rotor-speed tables as CSV (formats in scenario/config_files.hpp).

#include <array>
#include <string_view>

#include "quadsim/scenario/config_files.hpp"
#include "quadsim/scenario/detail/csv_table.hpp"
#include "quadsim/scenario/detail/schema.hpp"

namespace quadsim {

namespace {

// A table of rows t, then N values under a fixed header, times strictly increasing:
// each row's numbers, t first.
template <std::size_t N>
std::vector<std::array<double, N + 1>> timed_rows(const std::filesystem::path& file, const std::string& noun,
                                                  const std::array<std::string_view, N + 1>& header_names) {
  const csv::Table table(file, noun);
  table.require_fields(N + 1);
  const csv::Line& header = table.lines().front();
  std::string expected;
  for (std::string_view name : header_names) {
    if (!expected.empty()) expected.push_back(',');
    expected.append(name);  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on "," + string
  }
  for (std::size_t c = 0; c <= N; ++c) {
    if (header.fields[c].text != header_names[c]) {
      table.fail(header.number, header.fields[c].column,
                 "expected the header " + expected + ", got " + schema::in_quotes(header.fields[c].text));
    }
  }
  std::vector<std::array<double, N + 1>> rows;
  for (std::size_t r = 1; r < table.lines().size(); ++r) {
    const csv::Line& l = table.lines()[r];
    std::array<double, N + 1> row{};
    for (std::size_t c = 0; c <= N; ++c) row[c] = table.number(l, l.fields[c]);
    if (!rows.empty() && !(row[0] > rows.back()[0])) table.fail(l.number, l.fields[0].column, "times must increase");
    rows.push_back(row);
  }
  if (rows.empty()) table.fail(header.number, 1, "no rows after the header");
  return rows;
}

}  // namespace

std::vector<WindRow> load_wind_table(const std::filesystem::path& file) {
  std::vector<WindRow> out;
  for (const auto& r : timed_rows<3>(file, "wind table", {"t", "wx", "wy", "wz"})) out.push_back({r[0], {r[1], r[2], r[3]}});
  return out;
}

RotorSpeedTable load_rotor_speed_table(const std::filesystem::path& file) {
  std::vector<RotorSpeedRow> out;
  const auto rows = timed_rows<4>(file, "rotor-speed table", {"t", "w1", "w2", "w3", "w4"});
  for (const auto& r : rows) {
    for (std::size_t c = 1; c <= 4; ++c) {
      if (r[c] < 0.0) {
        throw ScenarioError({file.string(), 0, 0, "", "rotor speeds must be >= 0 (got " + schema::format_number(r[c]) +
                                                          " at t = " + schema::format_number(r[0]) + " s)"});
      }
    }
    out.push_back({r[0], RotorVector(r[1], r[2], r[3], r[4])});
  }
  return RotorSpeedTable(std::move(out));
}

}  // namespace quadsim
