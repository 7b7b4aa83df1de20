#pragma once
// Wind: the air's velocity field w_W(p, t) in the world frame [m/s], as pure functions
// (docs/model.md, "Wind"). Four parts add up:
//   mean       a constant vector, scaled with height by a power or logarithmic shear law;
//   table      a time series (table_W_m_s) t, wx, wy, wz, linear between rows;
//   gusts      MIL-F-8785C discrete 1 - cos gusts, per axis;
//   turbulence Dryden, MIL-F-8785C / MIL-HDBK-1797 low-altitude form: forming filters
//              driven by Gaussian noise, one state per vehicle. The filters are pure
//              (advance_dryden takes the deviates); the engine owns the seeded streams.
// The first three are deterministic in (p, t): wind_field_W. The engine samples the
// turbulence once per tick and holds it over the tick.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "quadsim/fields/fields.hpp"

namespace quadsim {

enum class ShearLaw {
  none,   // the mean wind at every height
  power,  // w(z) = w_ref (z / z_ref)^alpha
  log,    // w(z) = w_ref ln(z / z0) / ln(z_ref / z0)
};
template <>
struct EnumNames<ShearLaw> {
  static constexpr std::array<std::string_view, 3> names{"none", "power", "log"};
};

struct WindShear {
  ShearLaw law = ShearLaw::none;
  double reference_height_m = 10.0;  // z_ref, above the ground, where the mean is given [m]
  double exponent = 1.0 / 7.0;       // alpha, power law: 1/7 for open terrain (Hellmann) [-]
  double roughness_m = 0.03;         // z0, log law: 0.03 m for open grassland (WMO) [m]
};

// MIL-F-8785C, Sec. 3.7.4: on each axis i, with x = speed (t - start_i),
//   w_i = 0 for x < 0,  A_i / 2 (1 - cos(pi x / d_i)) for 0 <= x <= d_i,  A_i beyond.
// A gust that ends is a second gust of opposite amplitude.
struct DiscreteGust {
  Eigen::Vector3d amplitude_W_m_s = Eigen::Vector3d::Zero();  // A, per world axis [m/s]
  Eigen::Vector3d length_m = Eigen::Vector3d::Ones();         // d, the distance to full amplitude, > 0 [m]
  Eigen::Vector3d start_s = Eigen::Vector3d::Zero();          // when x = 0, per axis [s]
  double speed_m_s = 1.0;  // the speed at which the gust's shape passes the vehicle, > 0 [m/s]
};

struct WindRow {
  double t_s = 0.0;
  Eigen::Vector3d w_W_m_s = Eigen::Vector3d::Zero();
};

// W20, the wind speed at 20 ft, of MIL-F-8785C's low-altitude intensities (Fig. 11).
enum class TurbulenceIntensity { light, moderate, severe };
template <>
struct EnumNames<TurbulenceIntensity> {
  static constexpr std::array<std::string_view, 3> names{"light", "moderate", "severe"};
};
double w20_m_s(TurbulenceIntensity intensity);

struct DrydenParams {
  bool enabled = false;
  double w20_m_s = 0.0;  // the wind speed at 20 ft that sets sigma_w = 0.1 W20, >= 0 [m/s]
  // The frozen-turbulence airspeed V, the vehicle's speed relative to the mean wind, is
  // at least this: at V = 0 the filters' time scales L / V are infinite and the gusts
  // would freeze [m/s].
  double airspeed_floor_m_s = 1.0;
};

struct WindParams {
  Eigen::Vector3d mean_W_m_s = Eigen::Vector3d::Zero();  // at the shear's reference height [m/s]
  WindShear shear;
  std::vector<WindRow> table_W_m_s;  // times strictly increasing; empty: none
  std::vector<DiscreteGust> gusts;
  DrydenParams turbulence;
  double ground_height_m = 0.0;  // the height the shear and the turbulence's altitude count from [m]

  // Whether any part can be non-zero (the engine skips the wind otherwise).
  bool any() const;
};

// The mean wind at height z_W [m]: the shear law applied to mean_W_m_s, zero at and below
// the ground (and below z0 for the log law).
Eigen::Vector3d mean_wind_W(const WindParams& params, double z_W_m);
// The table at t: linear between rows, the first row before it, the last after it.
Eigen::Vector3d table_wind_W(const std::vector<WindRow>& table, double t_s);
Eigen::Vector3d gust_wind_W(const std::vector<DiscreteGust>& gusts, double t_s);
// Mean + table + gusts at (p_W, t): everything but the turbulence [m/s].
Eigen::Vector3d wind_field_W(const WindParams& params, const Eigen::Vector3d& p_W_m, double t_s);
// Mean + table: what the turbulence is convected by [m/s].
Eigen::Vector3d steady_wind_W(const WindParams& params, const Eigen::Vector3d& p_W_m, double t_s);

// The Dryden scales at height h above the ground (MIL-F-8785C low altitude, h in feet
// clipped to [10, 1000]):
//   L_w = h,  L_u = L_v = h / (0.177 + 0.000823 h)^1.2,
//   sigma_w = 0.1 W20,  sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4.
struct DrydenScales {
  Eigen::Vector3d sigma_m_s;  // u, v, w [m/s]
  Eigen::Vector3d length_m;   // L_u, L_v, L_w [m]
};
DrydenScales dryden_scales(double w20_m_s, double height_m);

// The forming filters' state, for unit variance (the turbulence is sigma times the output):
//   u: 1st order, H(s) ~ 1 / (1 + T s);  v, w: 2nd order, H(s) ~ (1 + sqrt(3) T s) / (1 + T s)^2,
// with T = L / V, realised as x1' = -x1 / T + n, x2' = -x2 / T + x1, y = x1 + gamma x2 / T,
// gamma = 1 / sqrt(3) - 1.
struct DrydenState {
  double u = 0.0;
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  Eigen::Vector2d w = Eigen::Vector2d::Zero();
};

// A state drawn from the stationary distribution for these time scales [s], from five
// standard normal deviates: the turbulence is stationary from t = 0.
DrydenState stationary_dryden(const Eigen::Vector3d& T_s, const std::array<double, 5>& deviates);

// One step of dt [s], discretised exactly (the sampled process has the continuous one's
// covariance at every lag, for time scales fixed over the step), from five standard
// normal deviates.
void advance_dryden(DrydenState& state, const Eigen::Vector3d& T_s, double dt_s, const std::array<double, 5>& deviates);

// The unit-variance outputs of the u, v, w filters.
Eigen::Vector3d dryden_output(const DrydenState& state, const Eigen::Vector3d& T_s);

// The turbulence axes (MIL-HDBK-1797 low altitude): u along the horizontal steady wind
// (world x when it is calm), w up, v = w x u. Columns u, v, w in the world frame.
Eigen::Matrix3d turbulence_axes_W(const Eigen::Vector3d& steady_W_m_s);

// The turbulence at a vehicle at p_W moving at v_W at time t, in the world frame [m/s],
// from its filters' state; then the state advanced over dt_s with the same time scales
// T = L / V, V = max(|v_W - steady wind|, airspeed_floor_m_s).
Eigen::Vector3d sample_turbulence_W(const WindParams& params, DrydenState& state, const Eigen::Vector3d& p_W_m,
                                    const Eigen::Vector3d& v_W_m_s, double t_s, double dt_s,
                                    const std::array<double, 5>& deviates);
// The time scales T = L / V [s] the filters of a vehicle at p_W moving at v_W run at.
Eigen::Vector3d dryden_time_scales_s(const WindParams& params, const Eigen::Vector3d& p_W_m,
                                     const Eigen::Vector3d& v_W_m_s, double t_s);

// The fields of the parts a scenario writes as they are (fields/fields.hpp); the shear's
// keys follow its law.
void describe(Binder& b, WindShear& s);
void describe(Binder& b, DiscreteGust& g);
void describe(Binder& b, DrydenParams& d);  // W20 and the airspeed floor: `enabled` is whether it is given

// Throws ConfigError naming the field (relative to the wind) for a non-physical value.
void validate(const WindParams& params);

}  // namespace quadsim
