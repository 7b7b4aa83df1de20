#include "quadsim/engine/recorder.hpp"

#include <algorithm>
#include <stdexcept>

namespace quadsim {

LogRow log_row(const SimData& d, int vehicle) {
  const auto v = static_cast<std::size_t>(vehicle);
  const bool touching = std::any_of(d.contacts.begin(), d.contacts.end(), [&](const ContactEvent& e) {
    return e.vehicle == vehicle && e.phase != ContactPhase::end;
  });
  const ControlInput U = d.command[v] == CommandKind::control_input ? d.U[v] : ControlInput::Zero();
  LogRow row{d.t_s,          d.state[v],       euler_from_rotation(d.state[v].q_WB.toRotationMatrix()),
             d.w_rad_s[v],   d.w_cmd_rad_s[v], U,
             d.reference[v], d.commanded[v],   touching, std::nullopt, d.power[v], d.faults_active[v]};
  if (d.estimate[v].running) row.estimate = estimate_sample(d.estimate[v].ekf);
  return row;
}

Recorder::Recorder(int period_ticks, std::vector<RowSink*> sinks)
    : period_ticks_(period_ticks), sinks_(std::move(sinks)) {
  if (period_ticks_ < 1) throw std::invalid_argument("Recorder: period_ticks must be >= 1");
}

std::int64_t Recorder::observe(const SimModel& model, const SimData& data) {
  for (int v = 0; v < model.vehicle_count(); ++v) {
    const LogRow row = log_row(data, v);
    for (RowSink* sink : sinks_) sink->on_row(v, row);
  }
  return (data.tick / period_ticks_ + 1) * period_ticks_;
}

void RowBuffer::on_row(int vehicle, const LogRow& row) {
  const auto v = static_cast<std::size_t>(vehicle);
  if (rows_.size() <= v) rows_.resize(v + 1);
  rows_[v].push_back(row);
}

std::span<const LogRow> RowBuffer::rows(int vehicle) const {
  const auto v = static_cast<std::size_t>(vehicle);
  return v < rows_.size() ? std::span<const LogRow>(rows_[v]) : std::span<const LogRow>();
}

}  // namespace quadsim
