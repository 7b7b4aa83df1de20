#include "quadsim/controllers/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace quadsim {

namespace {


void require_samples(std::size_t n) {
  if (n < 2) throw std::invalid_argument("metrics: need at least two samples");
}

void check_sizes(std::size_t n_t, std::size_t n_a, std::size_t n_b) {
  if (n_t != n_a || n_t != n_b) throw std::invalid_argument("metrics: series of different lengths");
  require_samples(n_t);
}

template <class Accumulator>
Accumulator&& fed(Accumulator&& a, std::span<const double> t, std::span<const double> r, std::span<const double> y) {
  check_sizes(t.size(), r.size(), y.size());
  for (std::size_t i = 0; i < t.size(); ++i) a.add(t[i], r[i], y[i]);
  return std::forward<Accumulator>(a);
}

}  // namespace

void TimeMean::add(double t_s, double value) {
  if (has_previous_ && previous_t_s_ >= t_begin_s_ && t_s <= t_end_s_) {
    const double dt_s = t_s - previous_t_s_;
    integral_ += 0.5 * (previous_value_ + value) * dt_s;
    duration_s_ += dt_s;
  }
  has_previous_ = true;
  previous_t_s_ = t_s;
  previous_value_ = value;
}

double TimeMean::mean() const {
  if (duration_s_ <= 0.0) throw std::invalid_argument("metrics: empty time window");
  return integral_ / duration_s_;
}

void SteadyStateError::add(double t_s, double reference, double actual) {
  // A sample older than the window of this one is older than the window of the last.
  while (!window_.empty() && window_.front().t_s < t_s - window_s_) window_.pop_front();
  window_.push_back({t_s, std::abs(reference - actual)});
  ++samples_;
}

double SteadyStateError::value() const {
  require_samples(samples_);
  const double t_from_s = window_.back().t_s - window_s_;
  double sum = 0.0;
  std::size_t n = 0;
  for (const Sample& s : window_) {
    if (s.t_s < t_from_s) continue;
    sum += s.abs_error;
    ++n;
  }
  return sum / static_cast<double>(n);
}

TrackingAccumulator::TrackingAccumulator(double t_begin_s, double t_end_s)
    : t_begin_s_(t_begin_s), t_end_s_(t_end_s), squared_error_(t_begin_s, t_end_s) {}

void TrackingAccumulator::add(double t_s, double reference, double actual) {
  const double e = reference - actual;
  squared_error_.add(t_s, e * e);
  if (t_s >= t_begin_s_ && t_s <= t_end_s_) max_error_ = std::max(max_error_, std::abs(e));
  ++samples_;
}

TrackingMetrics TrackingAccumulator::result() const {
  require_samples(samples_);
  return {std::sqrt(squared_error_.mean()), max_error_};
}

StepAccumulator::StepAccumulator(double r_final, double settling_band)
    : r_final_(r_final), band_(settling_band), rise_begin_{0.1, kInf}, rise_end_{0.9, kInf} {}

void StepAccumulator::update_crossing(Crossing& c, double t_s, double actual) const {
  if (c.t_s != kInf) return;
  const double level = r_initial_ + c.fraction * (r_final_ - r_initial_);
  const double sign = r_final_ >= r_initial_ ? 1.0 : -1.0;
  if (sign * (actual - level) < 0.0) return;
  c.t_s = sign * (previous_actual_ - level) >= 0.0
              ? t_s
              : previous_t_s_ + (t_s - previous_t_s_) * (level - previous_actual_) / (actual - previous_actual_);
}

void StepAccumulator::update_band(double t_s, double actual) {
  if (last_was_outside_) settled_at_s_ = t_s;
  const double e = (actual - r_final_) / (r_final_ - r_initial_);  // signed fraction of the step beyond the target
  peak_ = std::max(peak_, e);
  last_was_outside_ = std::abs(e) > band_;
  ever_outside_ = ever_outside_ || last_was_outside_;
}

void StepAccumulator::add(double t_s, double reference, double actual) {
  steady_state_.add(t_s, reference, actual);
  if (!started_) {
    started_ = true;
    r_initial_ = reference;
  } else if (!stepped_ && reference != r_initial_) {
    stepped_ = true;
    t_step_s_ = t_s;
  }
  if (stepped_) {
    update_crossing(rise_begin_, t_s, actual);
    update_crossing(rise_end_, t_s, actual);
    update_band(t_s, actual);
  }
  previous_t_s_ = t_s;
  previous_actual_ = actual;
}

StepMetrics StepAccumulator::result() const {
  require_samples(steady_state_.samples());
  if (r_final_ == r_initial_ || !stepped_) throw std::invalid_argument("metrics: the reference has no step");
  StepMetrics m;
  m.t_step_s = t_step_s_;
  m.rise_time_s = rise_end_.t_s - rise_begin_.t_s;
  if (std::isnan(m.rise_time_s)) m.rise_time_s = kInf;
  m.overshoot_percent = 100.0 * peak_;
  if (!ever_outside_) {
    m.settling_time_s = 0.0;
  } else if (last_was_outside_) {
    m.settling_time_s = kInf;
  } else {
    m.settling_time_s = settled_at_s_ - t_step_s_;
  }
  m.steady_state_error = steady_state_.value();
  return m;
}

std::optional<double> StepAccumulator::step_time_s() const {
  if (!stepped_) return std::nullopt;
  return t_step_s_;
}

EffortAccumulator::EffortAccumulator(double hover_thrust_N, double t_begin_s, double t_end_s)
    : hover_thrust_N_(hover_thrust_N), thrust_squared_(t_begin_s, t_end_s), torque_squared_(t_begin_s, t_end_s) {}

void EffortAccumulator::add(double t_s, const ControlInput& U) {
  const double thrust_N = U[0] - hover_thrust_N_;
  thrust_squared_.add(t_s, thrust_N * thrust_N);
  torque_squared_.add(t_s, U.tail<3>().squaredNorm());
}

ControlEffort EffortAccumulator::result() const {
  return {std::sqrt(thrust_squared_.mean()), std::sqrt(torque_squared_.mean())};
}

StepMetrics step_metrics(std::span<const double> t, std::span<const double> r, std::span<const double> y, double band) {
  check_sizes(t.size(), r.size(), y.size());
  return fed(StepAccumulator(r.back(), band), t, r, y).result();
}

TrackingMetrics tracking_metrics(std::span<const double> t, std::span<const double> r, std::span<const double> y,
                                 double t_begin, double t_end) {
  return fed(TrackingAccumulator(t_begin, t_end), t, r, y).result();
}

double steady_state_error(std::span<const double> t, std::span<const double> r, std::span<const double> y,
                          double window_s) {
  return fed(SteadyStateError(window_s), t, r, y).value();
}

ControlEffort control_effort(std::span<const double> t, std::span<const ControlInput> U, double hover_thrust_N,
                             double t_begin, double t_end) {
  if (t.size() != U.size()) throw std::invalid_argument("metrics: series of different lengths");
  EffortAccumulator effort(hover_thrust_N, t_begin, t_end);
  for (std::size_t i = 0; i < t.size(); ++i) effort.add(t[i], U[i]);
  return effort.result();
}

}  // namespace quadsim
