#pragma once
// What the thrust-vector controllers share (cascaded_pid, se3): the thrust band and tilt
// bound that a commanded force vector is cut to, and the attitude that points the body's
// thrust axis along it at a set yaw (Mellinger and Kumar 2011, Section IV; Lee, Leok and
// McClamroch 2010, Eq. 14-16).

#include <Eigen/Core>

#include "quadsim/controllers/interface.hpp"
#include "quadsim/fields/fields.hpp"
#include "quadsim/models/airframe.hpp"

namespace quadsim {

// The keys, given at the controller's `limits` level.
struct ThrustLimits {
  double tilt_max_rad = 0.6;         // the thrust's angle from vertical [rad]
  double thrust_min_fraction = 0.1;  // of the airframe's maximum thrust 4 k w_max^2 [-]
  double thrust_max_fraction = 0.9;  // leaves the rest for attitude control [-]
};
// Binds the three keys at the level of the struct that holds them (not nested).
void describe_thrust_limits(Binder& b, ThrustLimits& t);
// thrust_min_fraction below thrust_max_fraction; throws ConfigError under `limits`.
void validate(const ThrustLimits& t);

// The limits in newtons for one airframe.
struct ThrustBand {
  double min_N = 0.0;
  double max_N = 0.0;
  double tilt_max_rad = 0.6;
};
ThrustBand thrust_band(const ThrustLimits& t, const AirframeParams& airframe);

// F_W cut to the band, vertical first (PX4's priority: hold the altitude, then tilt with
// what is left): F_z to [min_N cos(tilt_max), max_N], then the horizontal part to
// min(F_z tan(tilt_max), sqrt(max_N^2 - F_z^2)), its direction kept [N], W.
Eigen::Vector3d clamp_thrust_W_N(Eigen::Vector3d F_W_N, const ThrustBand& band);

// The attitude whose body z axis is along F_W and whose x axis points at the yaw psi_rad
// (projected onto the plane normal to F_W): R_WB_d = [b2 x b3, b2, b3] with b3 = F/|F|,
// b2 = b3 x b1c / |b3 x b1c|, b1c = (cos psi, sin psi, 0).
Eigen::Matrix3d attitude_for_thrust(const Eigen::Vector3d& F_W_N, double psi_rad);

// The attitude to command for F_W: attitude_for_thrust at the reference's yaw, or, in
// attitude-direct mode (the paper's S4-S6), the reference's own attitude.
Eigen::Matrix3d commanded_attitude(const Reference& ref, const Eigen::Vector3d& F_W_N);

// The collective thrust [N] for F_W at the attitude R_WB: its component along the body's
// z axis, or in attitude-direct mode the thrust whose vertical part is F_z (holding the
// altitude, the tilt's cosine taken at least 0.5); at least band.min_N.
double collective_thrust_N(const Reference& ref, const Eigen::Vector3d& F_W_N, const Eigen::Matrix3d& R_WB,
                           const ThrustBand& band);

}  // namespace quadsim
