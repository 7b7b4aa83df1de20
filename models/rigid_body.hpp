#pragma once
// Rigid-body state of the vehicle (the "data" in MuJoCo's model/data split) and the
// attitude conventions: R_WB = Rz(psi) Ry(theta) Rx(phi), Eq. (3).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <numbers>

namespace quadsim {

struct RigidBodyState {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();             // centre of mass, inertial frame [m]
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();             // velocity, inertial frame [m/s]
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  // attitude, body to inertial
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();             // body rates (p, q, r) [rad/s]
};

// Euler angles (phi, theta, psi) [rad], ZYX.
using EulerAngles = Eigen::Vector3d;

// Degrees to radians and back: files write angles in degrees, the models use radians.
inline constexpr double kDegToRad = std::numbers::pi / 180.0;
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;

Eigen::Matrix3d rotation_from_euler(const EulerAngles& eta);
Eigen::Quaterniond quaternion_from_euler(const EulerAngles& eta);
// phi, psi in (-pi, pi], theta in [-pi/2, pi/2]. Uses atan2 for theta as well, so it
// stays accurate next to the gimbal-lock singularity.
EulerAngles euler_from_rotation(const Eigen::Matrix3d& R_WB);

// W_eta of Eq. (5): w_B = W_eta * eta_dot. Singular at theta = (2a - 1) pi / 2 (E2).
Eigen::Matrix3d euler_rates_to_body_rates(const EulerAngles& eta);
// W_eta^{-1} of Eq. (4): eta_dot = W_eta^{-1} * w_B.
Eigen::Matrix3d body_rates_to_euler_rates(const EulerAngles& eta);

}  // namespace quadsim
