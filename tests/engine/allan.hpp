#pragma once
// The overlapping Allan deviation of a rate signal (IEEE Std 952-1997, annex C; Riley,
// NIST Handbook of Frequency Stability Analysis, 2008, eq. 14): with theta the running
// integral of the samples y_k at period T0 and tau = m T0,
//   sigma^2(tau) = sum_k (theta_{k+2m} - 2 theta_{k+m} + theta_k)^2 / (2 tau^2 (N - 2m)).
// For white noise of density N it is N / sqrt(tau); for a bias random walk of density K,
// K sqrt(tau / 3).

#include <cmath>
#include <cstddef>
#include <vector>

namespace quadsim::test {

inline double allan_deviation(const std::vector<double>& y, double period_s, std::size_t m) {
  std::vector<double> theta(y.size() + 1, 0.0);
  for (std::size_t k = 0; k < y.size(); ++k) theta[k + 1] = theta[k] + y[k] * period_s;
  const std::size_t n = theta.size();
  double sum = 0.0;
  for (std::size_t k = 0; k + 2 * m < n; ++k) {
    const double d = theta[k + 2 * m] - 2.0 * theta[k + m] + theta[k];
    sum += d * d;
  }
  const double tau_s = static_cast<double>(m) * period_s;
  return std::sqrt(sum / (2.0 * tau_s * tau_s * static_cast<double>(n - 2 * m)));
}

}  // namespace quadsim::test
