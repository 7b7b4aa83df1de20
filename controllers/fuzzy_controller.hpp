#pragma once
// The Takagi-Sugeno fuzzy flight controller of Section 2.3: one two-input fuzzy system
// per channel (z, x, y, phi, theta, psi), inputs (error, rate of the feedback signal),
// so twelve feedback signals in all, wired as in cascade.hpp. The altitude rule base is
// the paper's Table 1 (assets/rules/z.csv); rule bases and membership functions are data.

#include <ostream>

#include "quadsim/controllers/cascade.hpp"
#include "quadsim/controllers/fuzzy.hpp"
#include "quadsim/controllers/interface.hpp"
#include "quadsim/models/airframe.hpp"

namespace quadsim {

// Maps the rule output y (the table's scale) to the channel command gain (y - neutral).
// For z, neutral = 60 is Table 1's (Z, Z) entry, which is hover: U1 = (m g + gain (y - 60))
// / (C_phi C_theta). gain [N per unit] = m g / 60 makes thrust proportional to y, a
// throttle-like scale.
struct OutputScale {
  double neutral = 0.0;  // rule output that commands nothing [table units]
  double gain = 1.0;     // command per table unit: [rad], [N] or [N m] per unit
  friend bool operator==(const OutputScale&, const OutputScale&) = default;
};
void describe(Binder& b, OutputScale& o);

// Two inputs: (error, feedback rate), in that order.
struct FuzzyChannel {
  TsSystem system;
  OutputScale output;
};

struct FuzzyConfig {
  FuzzyChannel x, y, z, phi, theta, psi;
  CascadeLimits limits;
  VehicleModel model;
};

// The fuzzy controller is memoryless; the struct keeps the step signature uniform.
struct FuzzyState {};

// The rule output (table scale) of one channel.
double rule_output(const FuzzyChannel& channel, double error, double feedback_rate);

// The channel's command: gain (rule_output - neutral).
double channel_command(const FuzzyChannel& channel, double error, double feedback_rate);

// `commanded`, if given, receives the outer loops' attitude set point.
ControlInput fuzzy_step(const Reference& ref, const FlightMeasurement& meas, FuzzyState& state,
                        const FuzzyConfig& config, double dt_s, AttitudeCommand* commanded = nullptr);

struct GridAxis {
  double min = -1.0;
  double max = 1.0;
  int samples = 41;  // >= 2
};

// The control surface (like the paper's Fig. 6) as CSV: header "error,rate,output", one
// row per grid point, error-major; inputs in their units, output in table units.
void write_control_surface_csv(std::ostream& out, const FuzzyChannel& channel, const GridAxis& error,
                               const GridAxis& rate);

}  // namespace quadsim
