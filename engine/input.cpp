#include "engine/input.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace quadsim {

namespace {

void check_row(const RotorSpeedRow& row, std::size_t i, double previous_t_s) {
  std::ostringstream msg;
  msg << "rotor speed table row " << i << ": ";
  if (!std::isfinite(row.t_s) || !row.w_rad_s.allFinite()) {
    msg << "values must be finite";
  } else if (i > 0 && row.t_s <= previous_t_s) {
    msg << "time " << row.t_s << " s must be greater than the previous row's " << previous_t_s << " s";
  } else if ((row.w_rad_s.array() < 0.0).any()) {
    msg << "rotor speeds must be >= 0";
  } else {
    return;
  }
  throw std::invalid_argument(msg.str());
}

}  // namespace

RotorSpeedTable::RotorSpeedTable(std::vector<RotorSpeedRow> rows) : rows_(std::move(rows)) {
  if (rows_.empty()) throw std::invalid_argument("rotor speed table has no rows");
  for (std::size_t i = 0; i < rows_.size(); ++i) check_row(rows_[i], i, i > 0 ? rows_[i - 1].t_s : 0.0);
}

RotorVector RotorSpeedTable::at(double t_s) const {
  const auto after =
      std::upper_bound(rows_.begin(), rows_.end(), t_s, [](double t, const RotorSpeedRow& row) { return t < row.t_s; });
  if (after == rows_.begin()) return rows_.front().w_rad_s;
  if (after == rows_.end()) return rows_.back().w_rad_s;
  const RotorSpeedRow& a = *(after - 1);
  const double s = (t_s - a.t_s) / (after->t_s - a.t_s);
  return a.w_rad_s + s * (after->w_rad_s - a.w_rad_s);
}

}  // namespace quadsim
