#include "quadsim/models/downwash.hpp"

#include <cmath>
#include <numbers>

namespace quadsim {

namespace {

double smoothstep(double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  return x * x * (3.0 - 2.0 * x);
}

}  // namespace

Eigen::Vector3d wake_velocity_W(const DownwashParams& p, const WakeSource& src, const Eigen::Vector3d& p_W_m) {
  const Eigen::Vector3d d_W = p_W_m - src.p_W_m;
  const double s_m = d_W.dot(src.axis_W);  // along the wake, below the rotor plane
  if (s_m <= 0.0 || s_m >= p.range_m || src.thrust_N <= 0.0) return Eigen::Vector3d::Zero();
  const double rc_m = std::sqrt(10.0) * src.rotor_radius_m + p.spreading_rate * s_m;
  const double r2_m2 = (d_W - s_m * src.axis_W).squaredNorm();
  const double eta2 = r2_m2 / (rc_m * rc_m);
  if (eta2 >= 1.0) return Eigen::Vector3d::Zero();
  const double u_c_m_s = std::sqrt(5.0 * src.thrust_N / (p.air_density_kg_m3 * std::numbers::pi)) / rc_m;
  const double profile = (1.0 - eta2) * (1.0 - eta2);
  const double x4 = std::pow(s_m / p.range_m, 4);
  const double taper = (1.0 - x4) * (1.0 - x4);
  return (u_c_m_s * profile * taper * smoothstep(s_m / src.rotor_radius_m)) * src.axis_W;
}

void describe(Binder& b, DownwashParams& d) {
  b(d.enabled, {"enabled", "-", kAny,
                "each vehicle feels the others' rotor wakes (docs/engine.md, \"Downwash\"); no effect with one vehicle"});
  b(d.air_density_kg_m3, {"air_density_kg_m3", "kg/m^3", kPositive, "rho"});
  b(d.range_m, {"range_m", "m", kPositive, "the wake vanishes this far below its source"});
  b(d.spreading_rate, {"spreading_rate", "-", kPositive, "growth of the wake's radius per metre below the source"});
}

void validate(const DownwashParams& p) { check_fields(p); }

}  // namespace quadsim
