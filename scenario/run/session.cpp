#include "quadsim/scenario/run/session.hpp"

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

// sense, the caller's command for `vehicle` (write), every other vehicle's pilot, act.
template <class Write>
void Session::step_with(int vehicle, Write&& write) {
  if (vehicle < 0 || vehicle >= model().vehicle_count()) throw std::out_of_range("no vehicle " + std::to_string(vehicle));
  sense(model(), data_);
  write();
  for (int v = 0; v < model().vehicle_count(); ++v) {
    if (v != vehicle) apply_input(model(), data_, v, inputs_[static_cast<std::size_t>(v)]);
  }
  act(model(), data_);
}

void Session::step_rotor_speeds(int vehicle, const RotorVector& w_cmd_rad_s) {
  step_with(vehicle, [&] {
    data_.command[static_cast<std::size_t>(vehicle)] = CommandKind::rotor_speeds;
    data_.w_cmd_rad_s[static_cast<std::size_t>(vehicle)] = w_cmd_rad_s;
  });
}

void Session::step_control(int vehicle, const ControlInput& U) {
  step_with(vehicle, [&] {
    data_.command[static_cast<std::size_t>(vehicle)] = CommandKind::control_input;
    data_.U[static_cast<std::size_t>(vehicle)] = U;
  });
}

void Session::run(double duration_s) { quadsim::run(model(), data_, inputs_, {data_.t_s + duration_s, nullptr}); }

}  // namespace quadsim
