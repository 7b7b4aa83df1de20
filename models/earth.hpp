#pragma once
// The Earth at the flying site, as the sensors see it (docs/sensors.md, "The site"):
//   geodesy     WGS-84 (NIMA TR8350.2): geodetic <-> ECEF <-> local ENU about an origin;
//   atmosphere  the ISA troposphere (ISO 2533, ICAO Doc 7488): pressure against altitude;
//   geomagnetism a constant field per site from declination, inclination and intensity
//               (the WMM's elements), plus local anomalies as point dipoles (steel).
// quadsim's W is the local ENU frame at the site's origin: x east, y north, z up.

#include <Eigen/Core>
#include <vector>

#include "quadsim/fields/fields.hpp"

namespace quadsim {

// --- WGS-84 -------------------------------------------------------------------------------

inline constexpr double kWgs84A_m = 6378137.0;                // semi-major axis [m]
inline constexpr double kWgs84F = 1.0 / 298.257223563;        // flattening [-]
inline constexpr double kWgs84E2 = kWgs84F * (2.0 - kWgs84F);  // first eccentricity squared [-]

struct Geodetic {
  double latitude_rad = 0.0;
  double longitude_rad = 0.0;
  double height_m = 0.0;  // above the ellipsoid [m]
};

Eigen::Vector3d ecef_from_geodetic(const Geodetic& g);
// Bowring's iteration to convergence (four iterations reach 1e-12 rad anywhere near
// the surface): exact to the double's precision for |height| < 1e6 m.
Geodetic geodetic_from_ecef(const Eigen::Vector3d& p_ECEF_m);
// The rotation taking ECEF vectors into the ENU frame at `origin`.
Eigen::Matrix3d R_ENU_ECEF(const Geodetic& origin);
Eigen::Vector3d enu_from_geodetic(const Geodetic& g, const Geodetic& origin);
Geodetic geodetic_from_enu(const Eigen::Vector3d& p_ENU_m, const Geodetic& origin);

// --- ISA troposphere -------------------------------------------------------------------------

inline constexpr double kIsaLapse_K_m = 0.0065;        // temperature lapse rate L [K/m]
inline constexpr double kIsaT0_K = 288.15;             // sea-level temperature [K]
inline constexpr double kIsaP0_Pa = 101325.0;          // standard sea-level pressure [Pa]
inline constexpr double kIsaG0_m_s2 = 9.80665;         // standard gravity [m/s^2]
inline constexpr double kAirGasConstant_J_kgK = 287.05287;  // R / M for dry air [J/(kg K)]

// p(h) = p0 (1 - L h / T0)^(g0 / (R L)), h the altitude above mean sea level [m]; valid
// in the troposphere, h < 11 km (refused above by validate(SiteParams)).
double isa_pressure_Pa(double altitude_m, double sea_level_pressure_Pa);
// The inverse: the altitude a barometer reports for pressure p with the given QNH.
double isa_altitude_m(double pressure_Pa, double sea_level_pressure_Pa);
// Air density rho = p / (R T) at that altitude [kg/m^3]; dp/dh = -rho g0.
double isa_density_kg_m3(double altitude_m, double sea_level_pressure_Pa);

// --- Geomagnetism ---------------------------------------------------------------------------

// A permanent magnetic dipole fixed in the world: a steel or iron object's field.
struct MagneticDipole {
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();         // where it is [m]
  Eigen::Vector3d moment_W_A_m2 = Eigen::Vector3d::Zero();  // its moment m [A m^2]
};

// The Earth's field in ENU from the WMM's elements [uT]: horizontal H = F cos I along
// the bearing D east of true north, vertical component F sin I downward (I > 0 north of
// the magnetic equator).
Eigen::Vector3d earth_field_W_uT(double declination_rad, double inclination_rad, double intensity_uT);
// A dipole's field at p_W: B = mu0 / (4 pi) (3 r (m . r) - m) / |r|^3, r the unit vector
// from the dipole [uT]; zero at the dipole itself.
Eigen::Vector3d dipole_field_W_uT(const MagneticDipole& d, const Eigen::Vector3d& p_W_m);

// --- The site --------------------------------------------------------------------------------

// Where the world is on Earth, its air and its magnetic field. Defaults: PX4's SITL home
// (Zurich, 47.397742 N, 8.545594 E, 488 m), the ISA sea level, and that place's field
// rounded from NOAA's WMM for 2025 (docs/sensors.md).
struct SiteParams {
  double latitude_deg = 47.397742;         // of W's origin, WGS-84 [deg]
  double longitude_deg = 8.545594;         // [deg]
  double altitude_m = 488.0;               // of W's origin above mean sea level (taken as the ellipsoid) [m]
  double sea_level_pressure_Pa = kIsaP0_Pa;  // QNH [Pa]
  double declination_deg = 3.0;            // magnetic north east of true north [deg]
  double inclination_deg = 63.0;           // the field below the horizontal [deg]
  double intensity_uT = 48.0;              // total field F [uT]
  std::vector<MagneticDipole> magnetic_anomalies;
};

Geodetic site_origin(const SiteParams& s);
// The field at p_W: the Earth's plus every anomaly's [uT].
Eigen::Vector3d magnetic_field_W_uT(const SiteParams& s, const Eigen::Vector3d& p_W_m);

void describe(Binder& b, MagneticDipole& d);
void describe(Binder& b, SiteParams& s);

}  // namespace quadsim
