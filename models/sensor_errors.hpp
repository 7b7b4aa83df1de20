#pragma once
// What a sensor chip does to the quantity it measures (docs/sensors.md): pure functions
// of the true value and the deviates, so that the engine's sampling only draws numbers.
//   y = Q(sat(F(M x + b + n)))
// with M the scale-factor and misalignment matrix (I + errors, fixed at turn-on), b the
// bias (turn-on value plus a random walk or a Gauss-Markov drift), n white noise, F the
// chip's anti-alias filter, sat the full-scale range and Q the quantiser.

#include <Eigen/Core>

namespace quadsim {

// The chip's fixed transfer for one triad (a gyro's or an accelerometer's three axes).
struct TriadTransfer {
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();  // scale factor on the diagonal, misalignment off it [-]
  double range = 0.0;       // full scale: outputs clip to [-range, range]; 0: no clipping [unit]
  double resolution = 0.0;  // one LSB; 0: not quantised [unit]
};

// Rounds to the nearest multiple of `resolution` (0: unchanged).
double quantise(double x, double resolution);
// Clips each axis to the range, then quantises it.
Eigen::Vector3d digitise(const Eigen::Vector3d& x, const TriadTransfer& t);

// M = I + diag(scale deviates s) + off-diagonal misalignment deviates a (radians, small
// angles: row i, column j != i), from six and three standard normal deviates.
Eigen::Matrix3d scale_misalignment(const Eigen::Vector3d& scale_error, const Eigen::Matrix<double, 6, 1>& misalignment_rad);

// One step of a first-order Gauss-Markov process of stationary standard deviation sigma
// and correlation time tau over dt: b' = phi b + sigma sqrt(1 - phi^2) w, phi = exp(-dt / tau),
// w a standard normal deviate. Its variance stays sigma^2 and its autocorrelation is
// exp(-|lag| / tau) (Maybeck, Stochastic Models, Estimation and Control, vol. 1, 4.11).
struct GaussMarkov {
  double phi = 0.0;    // exp(-dt / tau) [-]
  double gain = 0.0;   // sigma sqrt(1 - phi^2) [unit]
};
GaussMarkov gauss_markov(double sigma, double tau_s, double dt_s);
inline double step(const GaussMarkov& g, double b, double w) { return g.phi * b + g.gain * w; }

// The discrete first-order low-pass y' = y + alpha (x - y), alpha = 1 - exp(-2 pi fc dt):
// the exact step of dy/dt = 2 pi fc (x - y) for x held over dt. fc = 0: alpha = 1 (no filter).
double low_pass_alpha(double cutoff_hz, double dt_s);

}  // namespace quadsim
