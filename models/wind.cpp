#include "quadsim/models/wind.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>


namespace quadsim {

namespace {

constexpr double kFoot_m = 0.3048;
constexpr double kKnot_m_s = 1852.0 / 3600.0;
// gamma of the v, w filters' output y = x1 + gamma x2 / T (wind.hpp).
const double kGamma = 1.0 / std::numbers::sqrt3 - 1.0;

// I_k = int_0^h tau^k exp(-x tau) d tau for k = 0, 1, 2: by its series while x h < 1
// (the closed forms lose digits to cancellation there), else closed.
std::array<double, 3> exponential_moments(double x, double h) {
  const double xh = x * h;
  std::array<double, 3> I{};
  if (xh < 1.0) {
    for (int k = 0; k < 3; ++k) {
      double term = std::pow(h, k + 1);  // (-x)^j h^(k+j+1) / j!
      double sum = 0.0;
      for (int j = 0; j < 40 && std::abs(term) > 1e-18 * std::abs(sum); ++j) {
        sum += term / (k + j + 1);
        term *= -xh / (j + 1);
      }
      I[static_cast<std::size_t>(k)] = sum;
    }
    return I;
  }
  const double e = std::exp(-xh);
  I[0] = (1.0 - e) / x;
  I[1] = (1.0 - e * (1.0 + xh)) / (x * x);
  I[2] = (2.0 - e * (2.0 + 2.0 * xh + xh * xh)) / (x * x * x);
  return I;
}

// One exact step of x1' = -x1 / T + n, x2' = -x2 / T + x1 with n white of intensity 3 / T
// (so that y has unit variance): x(h) = Phi x(0) + chol(Q) (n_a, n_b).
void advance_second_order(Eigen::Vector2d& x, double T_s, double h, double n_a, double n_b) {
  const double beta = 1.0 / T_s;
  const double a = std::exp(-beta * h);
  const std::array<double, 3> I = exponential_moments(2.0 * beta, h);
  const double q = 3.0 * beta;
  const double l11 = std::sqrt(q * I[0]);
  const double l21 = q * I[1] / l11;
  const double l22 = std::sqrt(std::max(q * I[2] - l21 * l21, 0.0));
  const Eigen::Vector2d before = x;
  x.x() = a * before.x() + l11 * n_a;
  x.y() = a * (before.y() + h * before.x()) + l21 * n_a + l22 * n_b;
}

void validate_shear(const WindShear& s) {
  check_fields(s);
  if (s.law == ShearLaw::log && s.roughness_m >= s.reference_height_m) {
    std::ostringstream why;
    why << "must be below reference_height_m (got " << s.roughness_m << ")";
    throw ConfigError(FieldPath() / "roughness_m", why.str());
  }
}

void validate_table(const std::vector<WindRow>& table) {
  for (std::size_t i = 0; i < table.size(); ++i) {
    const FieldPath at = (FieldPath() / "table_W_m_s")[i];
    if (!std::isfinite(table[i].t_s) || !table[i].w_W_m_s.allFinite()) throw ConfigError(at, "must be finite");
    if (i > 0 && !(table[i].t_s > table[i - 1].t_s)) throw ConfigError(at, "must come after the row before: times increase");
  }
}

// Each part's problem named below its key in the wind.
template <class Check>
void checked(const FieldPath& at, Check&& check) {
  try {
    check();
  } catch (const ConfigError& e) {
    throw e.prefixed(at);
  }
}

// The turbulence's frame of reference at a vehicle: the steady wind it is convected by,
// the Dryden scales at the vehicle's height, and the filters' time scales T = L / V.
struct Convected {
  Eigen::Vector3d steady_W;
  DrydenScales scales;
  Eigen::Vector3d T_s;
};

Convected convected(const WindParams& p, const Eigen::Vector3d& p_W_m, const Eigen::Vector3d& v_W_m_s, double t_s) {
  const Eigen::Vector3d steady_W = steady_wind_W(p, p_W_m, t_s);
  const double V_m_s = std::max((v_W_m_s - steady_W).norm(), p.turbulence.airspeed_floor_m_s);
  const DrydenScales scales = dryden_scales(p.turbulence.w20_m_s, p_W_m.z() - p.ground_height_m);
  return {steady_W, scales, scales.length_m / V_m_s};
}

// w(z) / w(z_ref) at height z above the ground.
double shear_factor(const WindShear& s, double z_m) {
  switch (s.law) {
    case ShearLaw::none: return 1.0;
    case ShearLaw::power: return z_m <= 0.0 ? 0.0 : std::pow(z_m / s.reference_height_m, s.exponent);
    case ShearLaw::log:
      return z_m <= s.roughness_m ? 0.0 : std::log(z_m / s.roughness_m) / std::log(s.reference_height_m / s.roughness_m);
  }
  return 1.0;
}

}  // namespace

double w20_m_s(TurbulenceIntensity intensity) {
  switch (intensity) {
    case TurbulenceIntensity::light: return 15.0 * kKnot_m_s;
    case TurbulenceIntensity::moderate: return 30.0 * kKnot_m_s;
    case TurbulenceIntensity::severe: return 45.0 * kKnot_m_s;
  }
  return 0.0;
}

bool WindParams::any() const {
  return !mean_W_m_s.isZero(0.0) || !table_W_m_s.empty() || !gusts.empty() || (turbulence.enabled && turbulence.w20_m_s > 0.0);
}

Eigen::Vector3d mean_wind_W(const WindParams& p, double z_W_m) {
  return p.mean_W_m_s * shear_factor(p.shear, z_W_m - p.ground_height_m);
}

Eigen::Vector3d table_wind_W(const std::vector<WindRow>& table, double t_s) {
  if (table.empty()) return Eigen::Vector3d::Zero();
  if (t_s <= table.front().t_s) return table.front().w_W_m_s;
  if (t_s >= table.back().t_s) return table.back().w_W_m_s;
  const auto after = std::upper_bound(table.begin(), table.end(), t_s, [](double t, const WindRow& r) { return t < r.t_s; });
  const WindRow& a = *(after - 1);
  const double f = (t_s - a.t_s) / (after->t_s - a.t_s);
  return a.w_W_m_s + f * (after->w_W_m_s - a.w_W_m_s);
}

Eigen::Vector3d gust_wind_W(const std::vector<DiscreteGust>& gusts, double t_s) {
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  for (const DiscreteGust& g : gusts) {
    for (int i = 0; i < 3; ++i) {
      const double x_m = g.speed_m_s * (t_s - g.start_s[i]);
      if (x_m <= 0.0) continue;
      w[i] += x_m >= g.length_m[i] ? g.amplitude_W_m_s[i]
                                   : 0.5 * g.amplitude_W_m_s[i] * (1.0 - std::cos(std::numbers::pi * x_m / g.length_m[i]));
    }
  }
  return w;
}

Eigen::Vector3d steady_wind_W(const WindParams& p, const Eigen::Vector3d& p_W_m, double t_s) {
  return mean_wind_W(p, p_W_m.z()) + table_wind_W(p.table_W_m_s, t_s);
}

Eigen::Vector3d wind_field_W(const WindParams& p, const Eigen::Vector3d& p_W_m, double t_s) {
  return steady_wind_W(p, p_W_m, t_s) + gust_wind_W(p.gusts, t_s);
}

DrydenScales dryden_scales(double w20, double height_m) {
  const double h_ft = std::clamp(height_m / kFoot_m, 10.0, 1000.0);
  const double c = 0.177 + 0.000823 * h_ft;
  const double L_uv_m = h_ft / std::pow(c, 1.2) * kFoot_m;
  const double sigma_w = 0.1 * w20;
  const double sigma_uv = sigma_w / std::pow(c, 0.4);
  return {Eigen::Vector3d(sigma_uv, sigma_uv, sigma_w), Eigen::Vector3d(L_uv_m, L_uv_m, h_ft * kFoot_m)};
}

DrydenState stationary_dryden(const Eigen::Vector3d& T_s, const std::array<double, 5>& n) {
  // The stationary covariance of (x1, x2) is [[3/2, 3T/4], [3T/4, 3T^2/4]]; its Cholesky
  // factor is [[sqrt(3/2), 0], [3T / (4 sqrt(3/2)), sqrt(3/8) T]].
  const auto draw = [](double T, double a, double b) {
    const double l11 = std::sqrt(1.5);
    return Eigen::Vector2d(l11 * a, 0.75 * T / l11 * a + std::sqrt(0.375) * T * b);
  };
  return {n[0], draw(T_s[1], n[1], n[2]), draw(T_s[2], n[3], n[4])};
}

void advance_dryden(DrydenState& s, const Eigen::Vector3d& T_s, double dt_s, const std::array<double, 5>& n) {
  // u: an Ornstein-Uhlenbeck process, exactly u(t + h) = a u(t) + sqrt(1 - a^2) n.
  const double a = std::exp(-dt_s / T_s[0]);
  s.u = a * s.u + std::sqrt(-std::expm1(-2.0 * dt_s / T_s[0])) * n[0];
  advance_second_order(s.v, T_s[1], dt_s, n[1], n[2]);
  advance_second_order(s.w, T_s[2], dt_s, n[3], n[4]);
}

Eigen::Vector3d dryden_output(const DrydenState& s, const Eigen::Vector3d& T_s) {
  return {s.u, s.v.x() + kGamma * s.v.y() / T_s[1], s.w.x() + kGamma * s.w.y() / T_s[2]};
}

Eigen::Matrix3d turbulence_axes_W(const Eigen::Vector3d& steady_W) {
  const Eigen::Vector2d horizontal = steady_W.head<2>();
  const double speed = horizontal.norm();
  const Eigen::Vector3d u = speed > 1e-9 ? Eigen::Vector3d(horizontal.x() / speed, horizontal.y() / speed, 0.0)
                                         : Eigen::Vector3d::UnitX();
  Eigen::Matrix3d axes;
  axes.col(0) = u;
  axes.col(1) = Eigen::Vector3d::UnitZ().cross(u);
  axes.col(2) = Eigen::Vector3d::UnitZ();
  return axes;
}

Eigen::Vector3d dryden_time_scales_s(const WindParams& p, const Eigen::Vector3d& p_W_m, const Eigen::Vector3d& v_W_m_s,
                                     double t_s) {
  return convected(p, p_W_m, v_W_m_s, t_s).T_s;
}

Eigen::Vector3d sample_turbulence_W(const WindParams& p, DrydenState& state, const Eigen::Vector3d& p_W_m,
                                    const Eigen::Vector3d& v_W_m_s, double t_s, double dt_s,
                                    const std::array<double, 5>& deviates) {
  const Convected c = convected(p, p_W_m, v_W_m_s, t_s);
  const Eigen::Vector3d uvw = c.scales.sigma_m_s.cwiseProduct(dryden_output(state, c.T_s));
  advance_dryden(state, c.T_s, dt_s, deviates);
  return turbulence_axes_W(c.steady_W) * uvw;
}

void describe(Binder& b, WindShear& s) {
  b.tag(s.law, {"law", "-", kAny, "how the mean scales with the height above the ground"});
  if (s.law == ShearLaw::none) return;
  b(s.reference_height_m, {"reference_height_m", "m", kPositive, "z_ref, where the mean is given"});
  if (s.law == ShearLaw::power) {
    b(s.exponent, {"exponent", "-", {0.0, 1.0}, "alpha of w (z / z_ref)^alpha"});
  } else {
    b(s.roughness_m, {"roughness_m", "m", kPositive, "z0 of w ln(z / z0) / ln(z_ref / z0), below z_ref"});
  }
}

void describe(Binder& b, DiscreteGust& g) {
  b(g.amplitude_W_m_s, {"amplitude_m_s", "m/s", kAny, "A per world axis", Presence::required});
  b(g.length_m, {"length_m", "m", kPositive, "d per axis, the distance to full amplitude", Presence::required});
  b(g.start_s, {"start_s", "s", kAny, "when the gust begins, per axis"});
  b(g.speed_m_s, {"speed_m_s", "m/s", kPositive, "the speed at which the gust passes the vehicle: x = speed (t - start)",
                  Presence::required});
}

void describe(Binder& b, DrydenParams& d) {
  b(d.w20_m_s, {"w20_m_s", "m/s", kNonNegative, "the wind speed at 20 ft, sigma_w = 0.1 W20"});
  b(d.airspeed_floor_m_s, {"airspeed_floor_m_s", "m/s", kPositive, "the least airspeed the frozen-turbulence filters run at"});
}

void validate(const WindParams& p) {
  if (!p.mean_W_m_s.allFinite()) throw ConfigError(FieldPath() / "mean_W_m_s", "must be finite");
  checked(FieldPath() / "shear", [&] { validate_shear(p.shear); });
  validate_table(p.table_W_m_s);
  for (std::size_t i = 0; i < p.gusts.size(); ++i) checked((FieldPath() / "gusts")[i], [&] { check_fields(p.gusts[i]); });
  checked(FieldPath() / "turbulence", [&] { check_fields(p.turbulence); });
}

}  // namespace quadsim
