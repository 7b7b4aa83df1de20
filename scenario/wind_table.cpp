// Wind tables as CSV (format in scenario/config_files.hpp).

#include <array>
#include <string_view>

#include "quadsim/scenario/config_files.hpp"
#include "quadsim/scenario/detail/csv_table.hpp"
#include "quadsim/scenario/detail/schema.hpp"

namespace quadsim {

std::vector<WindRow> load_wind_table(const std::filesystem::path& file) {
  static constexpr std::array<std::string_view, 4> kHeader{"t", "wx", "wy", "wz"};
  const csv::Table table(file, "wind table");
  table.require_fields(kHeader.size());
  const csv::Line& header = table.lines().front();
  for (std::size_t c = 0; c < kHeader.size(); ++c) {
    if (header.fields[c].text != kHeader[c]) {
      table.fail(header.number, header.fields[c].column,
                 "expected the header t,wx,wy,wz, got " + schema::in_quotes(header.fields[c].text));
    }
  }
  std::vector<WindRow> rows;
  for (std::size_t r = 1; r < table.lines().size(); ++r) {
    const csv::Line& l = table.lines()[r];
    const double t_s = table.number(l, l.fields[0]);
    if (!rows.empty() && !(t_s > rows.back().t_s)) table.fail(l.number, l.fields[0].column, "times must increase");
    rows.push_back({t_s, {table.number(l, l.fields[1]), table.number(l, l.fields[2]), table.number(l, l.fields[3])}});
  }
  if (rows.empty()) table.fail(header.number, 1, "no rows after the header");
  return rows;
}

}  // namespace quadsim
