#pragma once
// Motor model (paper, Section 3): linear throttle-to-speed map, first-order lag,
// saturation at w_max and cut-off below the idle throttle. A pure function of its inputs.

#include "quadsim/models/airframe.hpp"
#include "quadsim/models/mixer.hpp"

namespace quadsim {

struct MotorStep {
  RotorVector w_rad_s;      // rotor speeds at the end of the step [rad/s]
  RotorVector wdot_rad_s2;  // mean acceleration over the step, (w_end - w_start)/dt [rad/s^2]
};

// Target speed for a throttle command in [0, 1]: linear, throttle * w_max; zero below
// the idle throttle (cut-off); saturated at full throttle.
RotorVector throttle_to_target_speed(const MotorParams& motor, const RotorVector& throttle);

// Advances the rotors over dt toward w_cmd [rad/s]. The command is converted to throttle
// (w_cmd / w_max), so it saturates and cuts off as the throttle map says. The lag is
// integrated exactly: w(t+dt) = w* + (w(t) - w*) exp(-dt/tau). The reported acceleration
// is the secant, so that w varies linearly over the step for the integrators.
MotorStep step_motors(const MotorParams& motor, const RotorVector& w_rad_s, const RotorVector& w_cmd_rad_s,
                      double dt_s);
// The lag's factor over one step, exp(-dt/tau) (0 for an ideal motor) [-].
double motor_decay(const MotorParams& motor, double dt_s);
// The same as step_motors, bit for bit, with the decay precomputed for a fixed step.
MotorStep step_motors(const MotorParams& motor, const RotorVector& w_rad_s, const RotorVector& w_cmd_rad_s, double dt_s,
                      double decay);

}  // namespace quadsim
