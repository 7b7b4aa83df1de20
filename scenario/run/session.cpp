#include "quadsim/scenario/run/session.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace quadsim {

class Session::Rows final : public RowSink {
 public:
  Rows(std::vector<std::vector<TelemetryValues>>& rows, bool record) : rows_(rows), record_(record) {}
  void on_row(int vehicle, const LogRow& row) override {
    if (!record_) return;
    std::vector<TelemetryValues>& rows = rows_[static_cast<std::size_t>(vehicle)];
    if (rows.size() >= kMaxRows) {
      throw std::length_error("a session keeps at most " + std::to_string(kMaxRows) +
                              " rows per vehicle: reset it, or record none");
    }
    rows.push_back(telemetry_values(row));
  }

 private:
  std::vector<std::vector<TelemetryValues>>& rows_;
  bool record_;
};

Session::Session(Scenario scenario, bool record)
    : scenario_(std::move(scenario)),
      data_(*scenario_.model),
      rows_(static_cast<std::size_t>(scenario_.model->vehicle_count())),
      commanded_(rows_.size(), 0),
      sink_(std::make_unique<Rows>(rows_, record)),
      recorder_(std::make_unique<Recorder>(scenario_.telemetry_decimation, std::vector<RowSink*>{sink_.get()})) {
  begin();
}

// As run_scenario starts: fresh pilots, the t = 0 set points, then the recorder, which
// logs the row at t = 0.
Session::~Session() = default;

void Session::begin() {
  inputs_ = make_inputs(scenario_);
  for (int v = 0; v < model().vehicle_count(); ++v) {
    data_.reference[static_cast<std::size_t>(v)] = initial_reference(scenario_, v);
  }
  for (auto& rows : rows_) rows.clear();
  attach(model(), data_, *recorder_);
}

void Session::reset(std::optional<std::uint64_t> seed, std::vector<InitialCondition> initial) {
  data_.observers.detach(*recorder_);
  quadsim::reset(model(), data_, {seed, std::move(initial)});
  begin();
}

void Session::step() { quadsim::step(model(), data_, inputs_); }

void Session::step_rotor_speeds(int vehicle, const RotorVector& w_cmd_rad_s) {
  const VehicleCommand c = VehicleCommand::rotor_speeds(vehicle, w_cmd_rad_s);
  step_commands({&c, 1});
}

void Session::step_control(int vehicle, const ControlInput& U) {
  const VehicleCommand c = VehicleCommand::control(vehicle, U);
  step_commands({&c, 1});
}

// sense, the callers' commands, every other vehicle's pilot, act.
void Session::step_commands(std::span<const VehicleCommand> commands) {
  std::fill(commanded_.begin(), commanded_.end(), 0);
  for (const VehicleCommand& c : commands) {
    if (c.vehicle < 0 || c.vehicle >= model().vehicle_count()) throw std::out_of_range("no vehicle " + std::to_string(c.vehicle));
    commanded_[static_cast<std::size_t>(c.vehicle)] = 1;
  }
  sense(model(), data_);
  for (const VehicleCommand& c : commands) {
    const auto v = static_cast<std::size_t>(c.vehicle);
    data_.command[v] = c.kind;
    if (c.kind == CommandKind::rotor_speeds) data_.w_cmd_rad_s[v] = c.w_cmd_rad_s;
    else data_.U[v] = c.U;
  }
  for (int v = 0; v < model().vehicle_count(); ++v) {
    if (!commanded_[static_cast<std::size_t>(v)]) apply_input(model(), data_, v, inputs_[static_cast<std::size_t>(v)]);
  }
  act(model(), data_);
}

void Session::run(double duration_s) { quadsim::run(model(), data_, inputs_, {data_.t_s + duration_s, nullptr}); }

}  // namespace quadsim
