#include "quadsim/models/sensor_errors.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace quadsim {

double quantise(double x, double resolution) {
  return resolution > 0.0 ? resolution * std::nearbyint(x / resolution) : x;
}

Eigen::Vector3d digitise(const Eigen::Vector3d& x, const TriadTransfer& t) {
  Eigen::Vector3d y;
  for (int i = 0; i < 3; ++i) {
    const double clipped = t.range > 0.0 ? std::clamp(x[i], -t.range, t.range) : x[i];
    y[i] = quantise(clipped, t.resolution);
  }
  return y;
}

Eigen::Matrix3d scale_misalignment(const Eigen::Vector3d& scale_error, const Eigen::Matrix<double, 6, 1>& a) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  M.diagonal() += scale_error;
  M(0, 1) = a[0];
  M(0, 2) = a[1];
  M(1, 0) = a[2];
  M(1, 2) = a[3];
  M(2, 0) = a[4];
  M(2, 1) = a[5];
  return M;
}

GaussMarkov gauss_markov(double sigma, double tau_s, double dt_s) {
  const double phi = std::exp(-dt_s / tau_s);
  return {phi, sigma * std::sqrt(1.0 - phi * phi)};
}

double low_pass_alpha(double cutoff_hz, double dt_s) {
  return cutoff_hz > 0.0 ? 1.0 - std::exp(-2.0 * std::numbers::pi * cutoff_hz * dt_s) : 1.0;
}

}  // namespace quadsim
