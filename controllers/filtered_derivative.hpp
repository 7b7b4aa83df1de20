#pragma once
// The filtered derivative of Simulink's PID block, D(s) = N s / (s + N), discretised by
// backward Euler so that it is stable for any N dt:
//   d_k = (d_{k-1} + N (x_k - x_{k-1})) / (1 + N dt).
// Its memory is explicit: one FilteredDerivative per differentiated signal.

namespace quadsim {

struct FilteredDerivative {
  bool initialised = false;  // false until the first sample; that sample yields 0 (no kick)
  double previous_input = 0.0;
  double output = 0.0;  // d_k, in input units per second
};

// Feeds one sample x taken dt [s] after the previous one, with filter bandwidth
// N [rad/s], and returns the new derivative estimate.
double filtered_derivative(FilteredDerivative& state, double x, double N_rad_s, double dt_s);

}  // namespace quadsim
