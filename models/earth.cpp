#include "quadsim/models/earth.hpp"

#include "quadsim/models/rigid_body.hpp"

#include <cmath>
#include <numbers>

namespace quadsim {

namespace {

constexpr double kIsaExponent = kIsaG0_m_s2 / (kAirGasConstant_J_kgK * kIsaLapse_K_m);  // 5.25588 [-]
constexpr double kMu0Over4Pi_T_m_A = 1e-7;  // mu0 / (4 pi) [T m / A]

// The prime vertical radius of curvature N(phi) = a / sqrt(1 - e^2 sin^2 phi) [m].
double prime_vertical_radius_m(double latitude_rad) {
  const double s = std::sin(latitude_rad);
  return kWgs84A_m / std::sqrt(1.0 - kWgs84E2 * s * s);
}

}  // namespace

Eigen::Vector3d ecef_from_geodetic(const Geodetic& g) {
  const double n = prime_vertical_radius_m(g.latitude_rad);
  const double cl = std::cos(g.latitude_rad), sl = std::sin(g.latitude_rad);
  return {(n + g.height_m) * cl * std::cos(g.longitude_rad), (n + g.height_m) * cl * std::sin(g.longitude_rad),
          (n * (1.0 - kWgs84E2) + g.height_m) * sl};
}

Geodetic geodetic_from_ecef(const Eigen::Vector3d& p) {
  const double rho = std::hypot(p.x(), p.y());
  Geodetic g;
  g.longitude_rad = std::atan2(p.y(), p.x());
  // Fixed-point iteration on tan(phi) = (z + e^2 N sin phi) / rho, from the spherical guess.
  double phi = std::atan2(p.z(), rho * (1.0 - kWgs84E2));
  for (int i = 0; i < 8; ++i) {
    const double n = prime_vertical_radius_m(phi);
    phi = std::atan2(p.z() + kWgs84E2 * n * std::sin(phi), rho);
  }
  g.latitude_rad = phi;
  const double n = prime_vertical_radius_m(phi);
  // Of the two forms of h, the one that does not divide by a small cosine or sine.
  g.height_m = std::abs(std::cos(phi)) > 0.5 ? rho / std::cos(phi) - n : p.z() / std::sin(phi) - n * (1.0 - kWgs84E2);
  return g;
}

Eigen::Matrix3d R_ENU_ECEF(const Geodetic& o) {
  const double sl = std::sin(o.latitude_rad), cl = std::cos(o.latitude_rad);
  const double so = std::sin(o.longitude_rad), co = std::cos(o.longitude_rad);
  Eigen::Matrix3d R;
  R << -so, co, 0.0,            // east
      -sl * co, -sl * so, cl,   // north
      cl * co, cl * so, sl;     // up
  return R;
}

Eigen::Vector3d enu_from_geodetic(const Geodetic& g, const Geodetic& origin) {
  return R_ENU_ECEF(origin) * (ecef_from_geodetic(g) - ecef_from_geodetic(origin));
}

Geodetic geodetic_from_enu(const Eigen::Vector3d& p_ENU_m, const Geodetic& origin) {
  return geodetic_from_ecef(ecef_from_geodetic(origin) + R_ENU_ECEF(origin).transpose() * p_ENU_m);
}

double isa_pressure_Pa(double altitude_m, double sea_level_pressure_Pa) {
  return sea_level_pressure_Pa * std::pow(1.0 - kIsaLapse_K_m * altitude_m / kIsaT0_K, kIsaExponent);
}

double isa_altitude_m(double pressure_Pa, double sea_level_pressure_Pa) {
  return kIsaT0_K / kIsaLapse_K_m * (1.0 - std::pow(pressure_Pa / sea_level_pressure_Pa, 1.0 / kIsaExponent));
}

double isa_density_kg_m3(double altitude_m, double sea_level_pressure_Pa) {
  const double temperature_K = kIsaT0_K - kIsaLapse_K_m * altitude_m;
  return isa_pressure_Pa(altitude_m, sea_level_pressure_Pa) / (kAirGasConstant_J_kgK * temperature_K);
}

Eigen::Vector3d earth_field_W_uT(double declination_rad, double inclination_rad, double intensity_uT) {
  const double horizontal_uT = intensity_uT * std::cos(inclination_rad);
  return {horizontal_uT * std::sin(declination_rad), horizontal_uT * std::cos(declination_rad),
          -intensity_uT * std::sin(inclination_rad)};
}

Eigen::Vector3d dipole_field_W_uT(const MagneticDipole& d, const Eigen::Vector3d& p_W_m) {
  const Eigen::Vector3d r = p_W_m - d.p_W_m;
  const double distance_m = r.norm();
  if (distance_m == 0.0) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d u = r / distance_m;
  const Eigen::Vector3d B_T =
      kMu0Over4Pi_T_m_A * (3.0 * u * u.dot(d.moment_W_A_m2) - d.moment_W_A_m2) / (distance_m * distance_m * distance_m);
  return 1e6 * B_T;
}

Geodetic site_origin(const SiteParams& s) {
  return {s.latitude_deg * kDegToRad, s.longitude_deg * kDegToRad, s.altitude_m};
}

Eigen::Vector3d magnetic_field_W_uT(const SiteParams& s, const Eigen::Vector3d& p_W_m) {
  Eigen::Vector3d B = earth_field_W_uT(s.declination_deg * kDegToRad, s.inclination_deg * kDegToRad, s.intensity_uT);
  for (const MagneticDipole& d : s.magnetic_anomalies) B += dipole_field_W_uT(d, p_W_m);
  return B;
}

void describe(Binder& b, MagneticDipole& d) {
  b(d.p_W_m, {"p_W_m", "m", kAny, "where the dipole is"});
  b(d.moment_W_A_m2, {"moment_W_A_m2", "A m^2", kAny, "its moment, world frame (a steel beam: 1-10 A m^2)"});
}

void describe(Binder& b, SiteParams& s) {
  b(s.latitude_deg, {"latitude_deg", "deg", {-89.0, 89.0}, "of W's origin, WGS-84 (the poles excluded)"});
  b(s.longitude_deg, {"longitude_deg", "deg", {-180.0, 180.0}, "of W's origin, east positive"});
  b(s.altitude_m, {"altitude_m", "m", {-400.0, 9000.0}, "of W's origin above mean sea level; the ISA troposphere"});
  b(s.sea_level_pressure_Pa, {"sea_level_pressure_Pa", "Pa", {87000.0, 108500.0}, "QNH; the recorded extremes bound it"});
  b(s.declination_deg, {"declination_deg", "deg", {-180.0, 180.0}, "magnetic north east of true north (NOAA's WMM)"});
  b(s.inclination_deg, {"inclination_deg", "deg", {-90.0, 90.0}, "the field below the horizontal, positive north"});
  b(s.intensity_uT, {"intensity_uT", "uT", {20.0, 70.0}, "total field; the Earth's lies in 22-67 uT"});
  b(s.magnetic_anomalies, {"magnetic_anomalies", "", kAny, "point dipoles: steel near the flight"});
}

}  // namespace quadsim
