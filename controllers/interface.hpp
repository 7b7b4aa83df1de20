#pragma once
// The contract between the world and a flight controller. Controllers see only this
// (assembled from sensor readings), never Bullet, so the same controller flies both
// backends.

#include <Eigen/Core>
#include <limits>

#include "quadsim/models/mixer.hpp"
#include "quadsim/models/rigid_body.hpp"

namespace quadsim {

// The controller's view of the vehicle, built from sensor readings (truth, IMU, mocap).
struct FlightMeasurement {
  double t_s = 0.0;                               // sample time [s]
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // position, inertial frame [m]
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  // velocity, inertial frame [m/s]
  EulerAngles eta = EulerAngles::Zero();          // (phi, theta, psi), ZYX [rad]
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();  // body rates (p, q, r) [rad/s]
};

// The set point at one instant, from a reference generator.
struct Reference {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // position set point [m]
  // The set point's own derivatives, for a controller that feeds them forward
  // (cascaded_pid the velocity and acceleration, se3 all four): a smooth trajectory's
  // (min_snap), an axis signal's (a sine's, a ramp's slope), a circle's, a helix's, a
  // figure-eight's; zero for steps and waypoints [m/s], [m/s^2], [m/s^3], [m/s^4], W.
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d j_W = Eigen::Vector3d::Zero();  // jerk
  Eigen::Vector3d s_W = Eigen::Vector3d::Zero();  // snap
  double psi_rad = 0.0;                           // yaw set point [rad]
  double psi_rate_rad_s = 0.0;                    // its derivative [rad/s]
  double psi_accel_rad_s2 = 0.0;                  // its second derivative [rad/s^2]
  // When true, the attitude loops track eta_d directly (the paper's S4-S6) and the
  // position loops only hold altitude p_W.z(); eta_d.z() replaces psi_rad.
  bool attitude_direct = false;
  EulerAngles eta_d = EulerAngles::Zero();  // attitude set point [rad]
};

// What a cascade's outer loops asked the attitude loops for on a control tick, logged
// beside what the vehicle did (its thrust is U1). NaN: not commanded (open loop, or a
// controller without such a cascade).
struct AttitudeCommand {
  EulerAngles eta_rad = EulerAngles::Constant(std::numeric_limits<double>::quiet_NaN());  // (phi_d, theta_d, psi_d) [rad]
};

}  // namespace quadsim
