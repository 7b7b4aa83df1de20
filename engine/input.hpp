#pragma once
// Who drives the vehicle. The world is the same either way: the input source only
// produces rotor speed commands, which then go through the same motor model.

#include <functional>
#include <variant>
#include <vector>

#include "controllers/interface.hpp"
#include "models/mixer.hpp"

namespace quadsim {

using ReferenceFn = std::function<Reference(double t_s)>;
// Maps the set point and the measurement to U = [T, tau_phi, tau_theta, tau_psi]; dt_s
// is the control period [s]. It may keep state (filters, integrators).
using ControllerFn = std::function<ControlInput(const Reference&, const FlightMeasurement&, double dt_s)>;

// Closed loop: reference(t) and controller run at the control rate; mix() turns U into
// rotor speed commands.
struct ClosedLoop {
  ReferenceFn reference;
  ControllerFn controller;
};

struct RotorSpeedRow {
  double t_s = 0.0;                           // [s]
  RotorVector w_rad_s = RotorVector::Zero();  // rotor speed commands 1..4 [rad/s]
};

// Open loop: rotor speed commands from a table, linearly interpolated between rows,
// held before the first row and after the last. Evaluated at every physics tick.
class RotorSpeedTable {
 public:
  // Throws std::invalid_argument unless the rows are non-empty, finite, with strictly
  // increasing times and non-negative speeds.
  explicit RotorSpeedTable(std::vector<RotorSpeedRow> rows);
  RotorVector at(double t_s) const;
  const std::vector<RotorSpeedRow>& rows() const { return rows_; }

 private:
  std::vector<RotorSpeedRow> rows_;
};

using InputSource = std::variant<ClosedLoop, RotorSpeedTable>;

}  // namespace quadsim
