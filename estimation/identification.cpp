#include "quadsim/estimation/identification.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>

#include "quadsim/fields/config_error.hpp"
#include "quadsim/models/motor.hpp"
#include "quadsim/models/newton_euler.hpp"

namespace quadsim::identification {

namespace {

using Eigen::MatrixXd;
constexpr double kInf = std::numeric_limits<double>::infinity();
using Eigen::VectorXd;

// One scalar airframe field that the rigid-body fit moves.
struct Coordinate {
  std::string key;
  std::function<double&(AirframeParams&)> at;
  double scale;  // a typical magnitude where the base's value is 0: the finite difference's step and the solve's scaling
};

std::vector<Coordinate> vector_coordinates(const std::string& key, Eigen::Vector3d AirframeParams::*member, double scale) {
  std::vector<Coordinate> out;
  for (int i = 0; i < 3; ++i) {
    out.push_back({std::string(key).append("[").append(std::to_string(i)).append("]"),
                   [member, i](AirframeParams& a) -> double& { return (a.*member)[i]; }, scale});
  }
  return out;
}

std::vector<Coordinate> coordinates_of(FitParameter p) {
  switch (p) {
    case FitParameter::k_thrust:
      return {{"thrust_coeff_N_s2", [](AirframeParams& a) -> double& { return a.thrust_coeff_N_s2; }, 1e-8}};
    case FitParameter::k_torque:
      return {{"drag_torque_coeff_Nm_s2", [](AirframeParams& a) -> double& { return a.drag_torque_coeff_Nm_s2; }, 1e-10}};
    case FitParameter::inertia:
      return vector_coordinates("inertia_kg_m2", &AirframeParams::inertia_kg_m2, 1e-6);
    case FitParameter::drag:
      return vector_coordinates("linear_drag_kg_s", &AirframeParams::linear_drag_kg_s, 1e-3);
    case FitParameter::rotor_drag:
      return {{"rotor_drag_coeff_kg_rad", [](AirframeParams& a) -> double& { return a.rotor_drag_coeff_kg_rad; }, 1e-5}};
    case FitParameter::motor_time_constant:
      break;
  }
  return {};
}

// The motor's time constants as coordinates, for a log of throttles (the spin-down's
// made explicit).
std::vector<Coordinate> motor_lag_coordinates() {
  return {{"motor.time_constant_s", [](AirframeParams& a) -> double& { return a.motor.time_constant_s; }, 1e-3},
          {"motor.time_constant_down_s",
           [](AirframeParams& a) -> double& {
             if (!a.motor.time_constant_down_s) a.motor.time_constant_down_s = a.motor.time_constant_s;
             return *a.motor.time_constant_down_s;
           },
           1e-3}};
}

AirframeParams with_values(AirframeParams a, const std::vector<Coordinate>& coords, const VectorXd& theta) {
  for (std::size_t j = 0; j < coords.size(); ++j) coords[j].at(a) = theta[static_cast<Eigen::Index>(j)];
  return a;
}

// Disjoint runs of samples spanning at least window_s each, from the first row at or
// after from_s, none in contact. Disjoint, they share no logged sample, so their errors
// are independent.
struct Window {
  std::size_t first = 0, last = 0;
};

std::vector<Window> disjoint_windows(std::span<const LogSample> s, double window_s, double from_s = -kInf) {
  std::vector<Window> out;
  std::size_t first = static_cast<std::size_t>(
      std::lower_bound(s.begin(), s.end(), from_s, [](const LogSample& x, double t) { return x.t_s < t; }) - s.begin());
  while (first < s.size()) {
    std::size_t last = first + 1;
    while (last < s.size() && s[last].t_s - s[first].t_s < window_s * (1.0 - 1e-9)) ++last;
    if (last >= s.size()) break;
    const bool touching = std::any_of(s.begin() + static_cast<std::ptrdiff_t>(first),
                                      s.begin() + static_cast<std::ptrdiff_t>(last) + 1,
                                      [](const LogSample& x) { return x.in_contact; });
    if (!touching) out.push_back({first, last});
    first = last + 1;
  }
  return out;
}

// The derivative's acceleration parts: dv_W/dt [m/s^2], then dw_B/dt [rad/s^2].
using Vector6 = Eigen::Matrix<double, 6, 1>;
Vector6 accelerations(const AirframeParams& a, const Eigen::Vector3d& g_W, const LogSample& s, const RotorVector& wdot) {
  const newton_euler::StateVector d =
      newton_euler::derivative(a, g_W, newton_euler::pack(s.state), {s.w_rad_s, wdot}, AirAtBody{});
  Vector6 out;
  out << d.segment<3>(3), d.segment<3>(10);
  return out;
}

// Per window, (integral of the model's accelerations - the measured change) / its length:
// the trapezoid rule over each logged interval, the rotor speeds linear over it (their
// secant is the rotor acceleration, as the motor model's).
VectorXd equation_error(const AirframeParams& a, const Eigen::Vector3d& g_W, std::span<const LogSample> s,
                        const std::vector<Window>& windows) {
  VectorXd r(static_cast<Eigen::Index>(6 * windows.size()));
  for (std::size_t k = 0; k < windows.size(); ++k) {
    const Window& w = windows[k];
    Vector6 integral = Vector6::Zero();
    for (std::size_t j = w.first; j < w.last; ++j) {
      const double h = s[j + 1].t_s - s[j].t_s;
      const RotorVector wdot = (s[j + 1].w_rad_s - s[j].w_rad_s) / h;
      integral += 0.5 * h * (accelerations(a, g_W, s[j], wdot) + accelerations(a, g_W, s[j + 1], wdot));
    }
    Vector6 measured;
    measured << s[w.last].state.v_W - s[w.first].state.v_W, s[w.last].state.w_B - s[w.first].state.w_B;
    r.segment<6>(static_cast<Eigen::Index>(6 * k)) = (integral - measured) / (s[w.last].t_s - s[w.first].t_s);
  }
  return r;
}

// The state at the window's end: Newton-Euler (RK4) from its first logged state, one step
// per logged interval, the rotor speeds linear over each.
RigidBodyState predicted(const AirframeParams& a, const Eigen::Vector3d& g_W, std::span<const LogSample> s,
                         const Window& w) {
  RigidBodyState x = s[w.first].state;
  for (std::size_t j = w.first; j < w.last; ++j) {
    const double h = s[j + 1].t_s - s[j].t_s;
    x = newton_euler::step(a, g_W, x, {s[j].w_rad_s, (s[j + 1].w_rad_s - s[j].w_rad_s) / h}, h, AirOverStep{});
  }
  return x;
}

// The rotation from `logged` to `q` as a rotation vector, the shorter way [rad].
Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& logged, const Eigen::Quaterniond& q) {
  Eigen::Quaterniond d = logged.conjugate() * q;
  if (d.w() < 0.0) d.coeffs() = -d.coeffs();
  const Eigen::AngleAxisd aa(d);
  return aa.angle() * aa.axis();
}

// Per window, the predicted state at its end minus the logged: position [m], attitude [rad].
VectorXd simulation_error(const AirframeParams& a, const Eigen::Vector3d& g_W, std::span<const LogSample> s,
                          const std::vector<Window>& windows) {
  VectorXd r(static_cast<Eigen::Index>(6 * windows.size()));
  for (std::size_t k = 0; k < windows.size(); ++k) {
    const RigidBodyState x = predicted(a, g_W, s, windows[k]);
    const RigidBodyState& logged = s[windows[k].last].state;
    r.segment<3>(static_cast<Eigen::Index>(6 * k)) = x.p_W - logged.p_W;
    r.segment<3>(static_cast<Eigen::Index>(6 * k + 3)) = rotation_vector(logged.q_WB, x.q_WB);
  }
  return r;
}

// Each of the six rows' mean square over the windows.
std::array<double, 6> group_mean_squares(const VectorXd& r) {
  std::array<double, 6> ms{};
  const Eigen::Index n = r.size() / 6;
  for (Eigen::Index k = 0; k < n; ++k) {
    for (int g = 0; g < 6; ++g) ms[g] += r[6 * k + g] * r[6 * k + g] / static_cast<double>(n);
  }
  return ms;
}

VectorXd row_weights(const std::array<double, 6>& mean_squares, Eigen::Index rows) {
  VectorXd w(rows);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const double ms = mean_squares[static_cast<std::size_t>(i % 6)];
    w[i] = ms > 0.0 ? 1.0 / ms : 1.0;
  }
  return w;
}

std::string joined(const std::vector<std::string>& keys) {
  std::string out;
  for (std::size_t i = 0; i < keys.size(); ++i) out += (i == 0 ? "" : i + 1 == keys.size() ? " and " : ", ") + keys[i];
  return out;
}

// Throws FitError if the log fixes only a combination of some coordinates: the scaled
// normal matrix's smallest eigenvalue against its largest.
void require_identifiable(const MatrixXd& normal, const std::vector<Coordinate>& coords) {
  const Eigen::VectorXd d = normal.diagonal().cwiseSqrt();
  for (Eigen::Index j = 0; j < d.size(); ++j) {
    if (!(d[j] > 0.0)) throw FitError("the log does not excite " + coords[static_cast<std::size_t>(j)].key);
  }
  const MatrixXd unit = d.cwiseInverse().asDiagonal() * normal * d.cwiseInverse().asDiagonal();
  const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(unit);
  if (eig.eigenvalues()[0] > 1e-14 * eig.eigenvalues()[eig.eigenvalues().size() - 1]) return;
  std::vector<std::string> keys;
  const VectorXd null = eig.eigenvectors().col(0);
  for (Eigen::Index j = 0; j < null.size(); ++j) {
    if (std::abs(null[j]) > 0.2) keys.push_back(coords[static_cast<std::size_t>(j)].key);
  }
  throw FitError("the log cannot tell " + joined(keys) + " apart: only a combination of them changes the model; fit "
                 "fewer of them");
}

struct GaussNewton {
  VectorXd theta;
  MatrixXd covariance;
  int iterations = 0;
  std::array<double, 6> rms{};
};

// The residuals of an airframe: six rows per window.
using Residual = std::function<VectorXd(const AirframeParams&)>;

// Weighted Gauss-Newton from `start` with the rows of each of the six quantities weighted
// by their inverse mean square at the current estimate (iteratively reweighted), the
// Jacobian by central differences (exact for the coordinates the model is affine in), a
// halved step while it does not lower the weighted error. The covariance is
// (J^T W J)^-1 with W from the residuals, corrected for the degrees of freedom.
GaussNewton solve(const AirframeParams& start, const std::vector<Coordinate>& coords, const Residual& of,
                  std::size_t windows) {
  const auto p = static_cast<Eigen::Index>(coords.size());
  VectorXd theta(p), scale(p);
  AirframeParams probe = start;
  for (Eigen::Index j = 0; j < p; ++j) {
    theta[j] = coords[static_cast<std::size_t>(j)].at(probe);
    scale[j] = std::max(std::abs(theta[j]), coords[static_cast<std::size_t>(j)].scale);
  }
  const auto residual = [&](const VectorXd& t) { return of(with_values(start, coords, t)); };
  const auto rows = static_cast<Eigen::Index>(6 * windows);
  const double dof = static_cast<double>(rows) / static_cast<double>(rows - p);
  constexpr int kMaxIterations = 50;
  VectorXd r = residual(theta);
  for (int it = 1; it <= kMaxIterations; ++it) {
    std::array<double, 6> ms = group_mean_squares(r);
    for (double& m : ms) m *= dof;
    const VectorXd w = row_weights(ms, rows);
    MatrixXd J(rows, p);  // d r / d (theta / scale)
    for (Eigen::Index j = 0; j < p; ++j) {
      const double step = 1e-5 * scale[j];
      VectorXd up = theta, down = theta;
      up[j] += step;
      down[j] -= step;
      J.col(j) = (residual(up) - residual(down)) * (scale[j] / (2.0 * step));
    }
    const MatrixXd normal = J.transpose() * w.asDiagonal() * J;
    require_identifiable(normal, coords);
    const Eigen::LDLT<MatrixXd> ldlt(normal);
    const VectorXd step = ldlt.solve(-(J.transpose() * w.asDiagonal() * r));
    const double before = r.dot(w.asDiagonal() * r);
    double length = 1.0;
    VectorXd next = theta + length * scale.cwiseProduct(step), r_next = residual(next);
    for (int halving = 0; halving < 20 && r_next.dot(w.asDiagonal() * r_next) > before; ++halving) {
      length *= 0.5;
      next = theta + length * scale.cwiseProduct(step);
      r_next = residual(next);
    }
    const VectorXd se = ldlt.solve(MatrixXd::Identity(p, p)).diagonal().cwiseSqrt();
    // Converged: the step is small against the standard errors, or, for a log the model
    // fits to rounding, against the values themselves.
    const double moved = (length * step).cwiseAbs().maxCoeff();
    const bool converged = (length * step).cwiseAbs().cwiseQuotient(se).maxCoeff() < 1e-6 || moved < 1e-10;
    theta = next;
    r = r_next;
    if (converged) {
      GaussNewton out;
      out.theta = theta;
      out.iterations = it;
      const std::array<double, 6> final_ms = group_mean_squares(r);
      for (int g = 0; g < 6; ++g) out.rms[static_cast<std::size_t>(g)] = std::sqrt(final_ms[static_cast<std::size_t>(g)]);
      // The covariance at the estimate, from its own residuals.
      std::array<double, 6> ms_dof = final_ms;
      for (double& m : ms_dof) m *= dof;
      const VectorXd w_final = row_weights(ms_dof, rows);
      out.covariance = scale.asDiagonal() * (J.transpose() * w_final.asDiagonal() * J).inverse() * scale.asDiagonal();
      return out;
    }
  }
  throw FitError("the fit did not converge in " + std::to_string(kMaxIterations) + " Gauss-Newton iterations");
}

// The motor lag over one direction: w_k - c_k = a (w_{k-1} - c_k), instrumented by
// z = w_{k-2} - c_k, which shares no noise with either side.
struct LagRows {
  double zy = 0.0, zx = 0.0, zz = 0.0;
  std::vector<std::array<double, 3>> rows;  // z, x, y
};

struct Lag {
  double tau_s = 0.0, std_error_s = 0.0;
};

Lag lag_from(const LagRows& d, double h_s, const char* direction) {
  const double a = d.zy / d.zx;
  if (!(a > 0.0 && a < 1.0)) {
    throw FitError(std::string("motor_time_constant: the rotor speeds do not follow their commands as a first-order lag on ")
                       .append(direction)
                       .append(" (decay per row ")
                       .append(number_text(a))
                       .append(", not in (0, 1))"));
  }
  double sse = 0.0;
  for (const auto& row : d.rows) sse += (row[2] - a * row[1]) * (row[2] - a * row[1]);
  const double var_a = sse / static_cast<double>(d.rows.size() - 1) * d.zz / (d.zx * d.zx);
  const double ln_a = std::log(a);
  return {-h_s / ln_a, h_s / (a * ln_a * ln_a) * std::sqrt(var_a)};
}

// Rows whose commands the motors follow as commanded: above the idle cut-off, below
// full throttle.
bool in_linear_range(const MotorParams& m, double command) {
  return command > m.idle_throttle * m.w_max_rad_s && command < 0.98 * m.w_max_rad_s;
}

std::pair<Lag, Lag> fit_motor_lag(const AirframeParams& base, std::span<const LogSample> s, std::size_t& rows_used) {
  if (s.size() < 3 || !s[2].w_cmd_rad_s.allFinite()) {
    throw FitError("motor_time_constant needs the commands the motors followed (w1_cmd .. w4_cmd)");
  }
  const double h = (s.back().t_s - s.front().t_s) / static_cast<double>(s.size() - 1);
  LagRows up, down;
  for (std::size_t k = 2; k < s.size(); ++k) {
    if (std::abs(s[k].t_s - s[k - 1].t_s - h) > 1e-6 * h) {
      throw FitError("motor_time_constant needs evenly spaced rows (the interval before t = " + number_text(s[k].t_s) +
                     " s is not the mean " + number_text(h) + " s)");
    }
    for (int i = 0; i < 4; ++i) {
      const double c = s[k].w_cmd_rad_s[i];
      if (!std::isfinite(c) || !in_linear_range(base.motor, c)) continue;
      const double z = s[k - 2].w_rad_s[i] - c, x = s[k - 1].w_rad_s[i] - c, y = s[k].w_rad_s[i] - c;
      LagRows& d = z < 0.0 ? up : down;
      d.zy += z * y;
      d.zx += z * x;
      d.zz += z * z;
      d.rows.push_back({z, x, y});
    }
  }
  for (const auto& [d, name] : {std::pair<const LagRows&, const char*>{up, "spin-up"}, {down, "spin-down"}}) {
    if (d.rows.size() < 20) {
      throw FitError("motor_time_constant: the log has " + std::to_string(d.rows.size()) + " " + name +
                     " rows with a command between idle and full throttle; the lag needs 20");
    }
  }
  rows_used = up.rows.size() + down.rows.size();
  return {lag_from(up, h, "spin-up"), lag_from(down, h, "spin-down")};
}

// A stage's windows, at least 5 per fitted value and 20. A log of throttles starts after
// 10 of the base's motor time constants, once its rotors' unknown initial speeds have
// decayed out of the reconstruction (to e^-10 of their error).
std::vector<Window> windows_for(std::span<const LogSample> samples, const AirframeParams& base, double window_s,
                                std::size_t values) {
  const MotorParams& m = base.motor;
  const double settle_s = 10.0 * std::max(m.time_constant_s, m.time_constant_down_s.value_or(m.time_constant_s));
  const double from_s = logs_throttle(samples) ? samples.front().t_s + settle_s : -kInf;
  std::vector<Window> windows = disjoint_windows(samples, window_s, from_s);
  const std::size_t needed = std::max<std::size_t>(20, 5 * values);
  if (windows.size() < needed) {
    throw FitError("the log has " + std::to_string(windows.size()) + " windows of " + number_text(window_s) +
                   " s in free flight; fitting " + std::to_string(values) + " values needs " + std::to_string(needed));
  }
  return windows;
}

std::vector<FitParameter> checked(const std::vector<FitParameter>& fit) {
  if (fit.empty()) throw FitError("nothing to fit");
  for (std::size_t i = 0; i < fit.size(); ++i) {
    if (std::count(fit.begin(), fit.end(), fit[i]) > 1) throw FitError(std::string(name_of(fit[i])) + " is listed twice");
  }
  return fit;
}

}  // namespace

bool logs_throttle(std::span<const LogSample> samples) {
  return !samples.empty() && !std::isfinite(samples.front().w_rad_s[0]) && std::isfinite(samples.front().throttle[0]);
}

std::vector<LogSample> with_rotor_speeds(const AirframeParams& a, std::span<const LogSample> samples) {
  const MotorParams& m = a.motor;
  const auto target = [&](double throttle, double supply_V) {
    return throttle < m.idle_throttle ? 0.0 : steady_speed_rad_s(a, throttle * supply_V);
  };
  std::vector<LogSample> out(samples.begin(), samples.end());
  // The first row steady at the speed of the first interval's throttle (quadsim's row at
  // t = 0 has no throttle yet).
  const LogSample& first = out[out.size() > 1 ? 1 : 0];
  for (int i = 0; i < 4; ++i) out[0].w_rad_s[i] = target(first.throttle[i], out[0].supply_V);
  for (std::size_t k = 1; k < out.size(); ++k) {
    const MotorDecay decay = motor_decay(m, out[k].t_s - out[k - 1].t_s);
    for (int i = 0; i < 4; ++i) {
      const double w_target = target(out[k].throttle[i], out[k - 1].supply_V), w = out[k - 1].w_rad_s[i];
      out[k].w_rad_s[i] = w_target + (w - w_target) * (w_target >= w ? decay.up : decay.down);
    }
  }
  return out;
}

FitResult fit(const AirframeParams& base, std::span<const LogSample> samples, const FitSettings& settings) {
  const std::vector<FitParameter> fit = checked(settings.fit);
  const bool throttle = logs_throttle(samples);
  if (throttle && !base.motor.electric) {
    throw FitError("a log of throttles and battery voltages (u1 .. u4, battery_V) needs the base's motor.electric to "
                   "turn them into rotor speeds (docs/propulsion.md)");
  }
  const bool lag = std::find(fit.begin(), fit.end(), FitParameter::motor_time_constant) != fit.end();
  std::vector<Coordinate> coords;
  for (FitParameter p : fit) {
    for (Coordinate& c : coordinates_of(p)) coords.push_back(std::move(c));
  }
  if (throttle && lag) {
    for (Coordinate& c : motor_lag_coordinates()) coords.push_back(std::move(c));
  }
  FitResult out;
  out.fitted = base;
  if (!coords.empty()) {
    const Eigen::Vector3d g_W(0.0, 0.0, -settings.gravity_m_s2);
    const auto stage = [&](const AirframeParams& start, double window_s, auto error, FitStage& out_stage) {
      const std::vector<Window> windows = windows_for(samples, base, window_s, coords.size());
      const auto of = [&](const AirframeParams& a) {
        if (settings.stopped && settings.stopped()) throw FitStopped("the fit was stopped");
        if (!throttle) return error(a, g_W, samples, windows);
        return error(a, g_W, std::span<const LogSample>(with_rotor_speeds(a, samples)), windows);
      };
      const GaussNewton gn = solve(start, coords, of, windows.size());
      out_stage = {gn.iterations, windows.size(), gn.rms};
      return gn;
    };
    const GaussNewton first = stage(base, settings.window_s, equation_error, out.equation_error);
    const AirframeParams after_first = with_values(base, coords, first.theta);
    const GaussNewton final = settings.refine_window_s > 0.0
                                  ? stage(after_first, settings.refine_window_s, simulation_error, out.refinement)
                                  : first;
    out.fitted = with_values(base, coords, final.theta);
    AirframeParams probe = base;
    for (std::size_t j = 0; j < coords.size(); ++j) {
      const auto i = static_cast<Eigen::Index>(j);
      out.values.push_back(
          {coords[j].key, coords[j].at(probe), first.theta[i], final.theta[i], std::sqrt(final.covariance(i, i))});
    }
  }
  if (lag && !throttle) {
    const auto [up, down] = fit_motor_lag(base, samples, out.motor_rows);
    out.values.push_back({"motor.time_constant_s", base.motor.time_constant_s, up.tau_s, up.tau_s, up.std_error_s});
    out.values.push_back({"motor.time_constant_down_s", base.motor.time_constant_down_s.value_or(base.motor.time_constant_s),
                          down.tau_s, down.tau_s, down.std_error_s});
    out.fitted.motor.time_constant_s = up.tau_s;
    out.fitted.motor.time_constant_down_s = down.tau_s;
  }
  try {
    validate(out.fitted);
  } catch (const ConfigError& e) {
    throw FitError(std::string("the fitted airframe is not physical: ").append(e.what()));
  }
  return out;
}

PredictionError prediction_error(const AirframeParams& params, std::span<const LogSample> s, double from_s,
                                 double window_s, double gravity_m_s2) {
  const Eigen::Vector3d g_W(0.0, 0.0, -gravity_m_s2);
  std::vector<LogSample> flown;  // a log of throttles, through this model's motors
  if (logs_throttle(s)) {
    flown = with_rotor_speeds(params, s);
    s = flown;
  }
  const auto from = std::lower_bound(s.begin(), s.end(), from_s, [](const LogSample& x, double t) { return x.t_s < t; });
  s = s.subspan(static_cast<std::size_t>(from - s.begin()));
  PredictionError out;
  out.window_s = window_s;
  double p_ss = 0.0, a_ss = 0.0;
  for (const Window& w : disjoint_windows(s, window_s)) {
    const RigidBodyState x = predicted(params, g_W, s, w);
    const RigidBodyState& logged = s[w.last].state;
    const WindowError e{s[w.first].t_s, (x.p_W - logged.p_W).norm(), rotation_vector(logged.q_WB, x.q_WB).norm() * kRadToDeg};
    out.windows.push_back(e);
    p_ss += e.position_m * e.position_m;
    a_ss += e.attitude_deg * e.attitude_deg;
    out.position_max_m = std::max(out.position_max_m, e.position_m);
    out.attitude_max_deg = std::max(out.attitude_max_deg, e.attitude_deg);
  }
  if (out.windows.empty()) {
    throw FitError("the held-out log has no window of " + number_text(window_s) + " s in free flight");
  }
  const auto n = static_cast<double>(out.windows.size());
  out.position_rms_m = std::sqrt(p_ss / n);
  out.attitude_rms_deg = std::sqrt(a_ss / n);
  return out;
}

}  // namespace quadsim::identification
