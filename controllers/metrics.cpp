#include "controllers/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace quadsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void check_sizes(std::size_t n_t, std::size_t n_a, std::size_t n_b) {
  if (n_t != n_a || n_t != n_b) throw std::invalid_argument("metrics: series of different lengths");
  if (n_t < 2) throw std::invalid_argument("metrics: need at least two samples");
}

// First time the actual signal, as a fraction of the step, reaches `fraction`; linear
// interpolation between samples.
double first_crossing(std::span<const double> t, std::span<const double> y, std::size_t from, double y0, double y1,
                      double fraction) {
  const double level = y0 + fraction * (y1 - y0);
  const double sign = y1 >= y0 ? 1.0 : -1.0;
  for (std::size_t i = std::max<std::size_t>(from, 1); i < t.size(); ++i)
    if (sign * (y[i] - level) >= 0.0) {
      if (sign * (y[i - 1] - level) >= 0.0) return t[i];
      return t[i - 1] + (t[i] - t[i - 1]) * (level - y[i - 1]) / (y[i] - y[i - 1]);
    }
  return kInf;
}

// Mean of f(i) over [t_begin, t_end] by the trapezoidal rule.
double time_mean(std::span<const double> t, double t_begin, double t_end, const std::function<double(std::size_t)>& f) {
  double integral = 0.0, duration = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i - 1] < t_begin || t[i] > t_end) continue;
    const double dt = t[i] - t[i - 1];
    integral += 0.5 * (f(i - 1) + f(i)) * dt;
    duration += dt;
  }
  if (duration <= 0.0) throw std::invalid_argument("metrics: empty time window");
  return integral / duration;
}

}  // namespace

double steady_state_error(std::span<const double> t, std::span<const double> r, std::span<const double> y,
                          double window_s) {
  check_sizes(t.size(), r.size(), y.size());
  const double t_from = t.back() - window_s;
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t_from) {
      sum += std::abs(r[i] - y[i]);
      ++n;
    }
  return sum / static_cast<double>(n);
}

StepMetrics step_metrics(std::span<const double> t, std::span<const double> r, std::span<const double> y, double band) {
  check_sizes(t.size(), r.size(), y.size());
  const double r0 = r.front(), r1 = r.back();
  if (r1 == r0) throw std::invalid_argument("metrics: the reference has no step");
  const std::size_t k =
      static_cast<std::size_t>(std::find_if(r.begin(), r.end(), [&](double v) { return v != r0; }) - r.begin());
  StepMetrics m;
  m.t_step_s = t[k];
  m.rise_time_s = first_crossing(t, y, k, r0, r1, 0.9) - first_crossing(t, y, k, r0, r1, 0.1);
  if (std::isnan(m.rise_time_s)) m.rise_time_s = kInf;

  const double span = r1 - r0;
  double peak = 0.0;
  std::size_t last_outside = k;
  bool ever_outside = false;
  for (std::size_t i = k; i < t.size(); ++i) {
    const double e = (y[i] - r1) / span;  // signed fraction of the step beyond the target
    peak = std::max(peak, e);
    if (std::abs(e) > band) {
      last_outside = i;
      ever_outside = true;
    }
  }
  m.overshoot_percent = 100.0 * peak;
  if (!ever_outside)
    m.settling_time_s = 0.0;
  else if (last_outside + 1 == t.size())
    m.settling_time_s = kInf;
  else
    m.settling_time_s = t[last_outside + 1] - m.t_step_s;
  m.steady_state_error = steady_state_error(t, r, y);
  return m;
}

TrackingMetrics tracking_metrics(std::span<const double> t, std::span<const double> r, std::span<const double> y,
                                 double t_begin, double t_end) {
  check_sizes(t.size(), r.size(), y.size());
  const auto e2 = [&](std::size_t i) { return (r[i] - y[i]) * (r[i] - y[i]); };
  TrackingMetrics m{std::sqrt(time_mean(t, t_begin, t_end, e2)), 0.0};
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t_begin && t[i] <= t_end) m.max_error = std::max(m.max_error, std::abs(r[i] - y[i]));
  return m;
}

ControlEffort control_effort(std::span<const double> t, std::span<const ControlInput> U, double hover_thrust_N,
                             double t_begin, double t_end) {
  if (t.size() != U.size()) throw std::invalid_argument("metrics: series of different lengths");
  const auto thrust2 = [&](std::size_t i) { return (U[i][0] - hover_thrust_N) * (U[i][0] - hover_thrust_N); };
  const auto torque2 = [&](std::size_t i) { return U[i].tail<3>().squaredNorm(); };
  return {std::sqrt(time_mean(t, t_begin, t_end, thrust2)), std::sqrt(time_mean(t, t_begin, t_end, torque2))};
}

}  // namespace quadsim
