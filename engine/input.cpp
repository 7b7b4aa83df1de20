#include "quadsim/engine/input.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace quadsim {

namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;  // clang 14 deduces no aggregate's arguments without it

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

void apply_input(const SimModel& m, SimData& d, int vehicle, InputSource& input) {
  const auto v = static_cast<std::size_t>(vehicle);
  std::visit(Overloaded{[&](ClosedLoop& loop) {
                          if (d.tick % m.control_period_ticks != 0) return;
                          d.reference[v] = loop.reference(d.t_s);
                          ControllerOutput out;
                          try {
                            out = loop.controller({d.t_s, m.control_period_ticks * m.dt_s, d.reference[v],
                                                   measurement(m, d, vehicle), &d.sensors[v]});
                          } catch (const ControllerLost& e) {
                            if (d.status.reason == StopReason::none) d.status = {StopReason::controller_lost, d.t_s, e.what()};
                            return;
                          }
                          d.command[v] = out.kind;
                          d.commanded[v] = out.commanded;
                          if (out.kind == CommandKind::control_input) {
                            d.U[v] = out.U;
                          } else {
                            d.w_cmd_rad_s[v] = out.w_cmd_rad_s;
                          }
                        },
                        [&](const RotorSpeedTable& table) {
                          d.w_cmd_rad_s[v] = table.at(static_cast<double>(d.tick + 1) * m.dt_s);
                          d.command[v] = CommandKind::rotor_speeds;
                        }},
             input);
}

void step(const SimModel& m, SimData& d, std::span<InputSource> inputs) {
  sense(m, d);
  for (std::size_t v = 0; v < inputs.size(); ++v) apply_input(m, d, static_cast<int>(v), inputs[v]);
  act(m, d);
}

const RunStatus& run(const SimModel& m, SimData& d, std::span<InputSource> inputs, const RunOptions& options) {
  if (d.status.reason == StopReason::duration || d.status.reason == StopReason::stop_requested) d.status = {};
  const std::int64_t end_tick = ticks_in(m, options.duration_s);
  while (d.status.reason == StopReason::none) {
    if (options.stop_flag && options.stop_flag->load(std::memory_order_relaxed) != 0) {
      d.status = {StopReason::stop_requested, d.t_s, "stop requested"};
    } else if (d.tick >= end_tick) {
      d.status = {StopReason::duration, d.t_s, "duration reached"};
    } else {
      step(m, d, inputs);
    }
    // A controller that was waiting on another process when a stop was asked for ends
    // its wait (or waits out its timeout, on a thread the signal did not reach): a stop.
    if (d.status.reason == StopReason::controller_lost && options.stop_flag &&
        options.stop_flag->load(std::memory_order_relaxed) != 0) {
      d.status = {StopReason::stop_requested, d.t_s, "stop requested"};
    }
  }
  return d.status;
}

}  // namespace quadsim
