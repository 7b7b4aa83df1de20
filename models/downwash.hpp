#pragma once
// Downwash: the air velocity one vehicle's rotor wake induces at a point, as a pure
// function of the source's pose and thrust. The engine sums it over the other vehicles
// into the wind each vehicle's drag acts on (docs/engine.md, "Downwash").
//
// The wake is one axisymmetric turbulent jet along the source's -z_B, carrying the
// rotors' momentum flux (momentum theory: the flux through any plane below the rotors is
// the thrust T). At axial distance s below the rotor plane and radial distance r from
// the wake's axis,
//   u(s, r) = u_c(s) (1 - r^2 / r_c(s)^2)^2        for r < r_c(s), else 0
//   r_c(s)  = r_c0 + spread * s                    (linear spreading of a round jet)
//   u_c(s)  = sqrt(5 T / (rho pi r_c(s)^2))         (flux rho int u^2 dA = T)
//   r_c0    = R sqrt(10)                            (u_c(0) = 2 v_h, the far-wake speed of
//                                                    the four discs, v_h = sqrt(T / (2 rho 4 pi R^2)))
// times an onset smoothstep(s / R) (the wake forms over the first rotor radius; zero at
// and above the rotor plane) and a range taper (1 - (s / L)^4)^2 (zero from s = L on).
// So the wake is continuous and finite everywhere, zero above the source, beside it and
// beyond its range, strongest on its axis, and decays smoothly with s.

#include <Eigen/Core>

#include "quadsim/fields/fields.hpp"

namespace quadsim {

struct DownwashParams {
  bool enabled = true;               // off: no vehicle feels another's wake
  double air_density_kg_m3 = 1.225;  // rho, ISA sea level [kg/m^3]
  double range_m = 10.0;             // L: the wake vanishes this far below its source [m]
  // d r_c / d s: a round jet's half-velocity radius grows 0.094 per unit length (Pope,
  // Turbulent Flows, 2000, Sec. 5.1); the profile's half-velocity radius is 0.541 r_c.
  double spreading_rate = 0.174;  // [-]
};

// One source of a wake: where its rotors are and what they push.
struct WakeSource {
  // Where the wake starts: the engine takes the centre of mass (the default airframe's
  // rotor plane is 35 mm above it, well inside the onset region) [m].
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_W = -Eigen::Vector3d::UnitZ();  // unit, the direction the wake flows: -z_B
  double thrust_N = 0.0;                               // total, >= 0 [N]
  double rotor_radius_m = 0.12;                        // R [m]
};

// The wake's air velocity at p_W_m [m/s], world frame: along axis_W.
Eigen::Vector3d wake_velocity_W(const DownwashParams& params, const WakeSource& source, const Eigen::Vector3d& p_W_m);

void describe(Binder& b, DownwashParams& d);

// Throws ConfigError naming the field (relative to the downwash) for a non-physical value.
void validate(const DownwashParams& params);

}  // namespace quadsim
