#pragma once
// An error-state extended Kalman filter for a multirotor (docs/estimation.md): the IMU
// propagates the nominal state (position, velocity, attitude, gyro and accelerometer
// biases), and GPS, barometer and magnetometer fixes correct it through the 19 error
// states below (Sola, "Quaternion kinematics for the error-state Kalman filter", 2017,
// sections 5 and 6: local attitude errors, q = q_nom (x) Exp(dtheta)). The GPS walk and
// the barometer drift are Gauss-Markov states of their own, so that a filter fed
// coloured sensor errors stays consistent. Pure: the engine owns the state and calls
// these at its sensors' samples.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "quadsim/fields/fields.hpp"
#include "quadsim/models/rigid_body.hpp"

namespace quadsim {

// The error state's blocks: position, velocity, attitude (body-frame rotation vector),
// gyro bias, accelerometer bias, GPS walk (W), barometer drift (altitude).
struct EkfIndex {
  static constexpr int p = 0, v = 3, theta = 6, bg = 9, ba = 12, gps = 15, baro = 18, n = 19;
};
using EkfVector = Eigen::Matrix<double, EkfIndex::n, 1>;
using EkfMatrix = Eigen::Matrix<double, EkfIndex::n, EkfIndex::n>;

// What the filter believes about its sensors: the engine fills it from the sensors'
// configs (the filter is tuned to the chips it flies), and the initial uncertainty.
struct EkfNoise {
  double gyro_noise_density_rad_s_rthz = 0.0;    // white [rad/s/sqrt(Hz)]
  double gyro_bias_walk_rad_s2_rthz = 0.0;       // [rad/s^2/sqrt(Hz)]
  double accel_noise_density_m_s2_rthz = 0.0;    // [m/s^2/sqrt(Hz)]
  double accel_bias_walk_m_s3_rthz = 0.0;        // [m/s^3/sqrt(Hz)]
  double gps_horizontal_noise_m = 0.0;           // white, per axis [m]
  double gps_vertical_noise_m = 0.0;             // [m]
  double gps_horizontal_drift_m = 0.0;           // Gauss-Markov std, per axis [m]
  double gps_vertical_drift_m = 0.0;             // [m]
  double gps_drift_time_s = 1.0;                 // [s]
  double gps_velocity_noise_m_s = 0.0;           // [m/s]
  double baro_noise_m = 0.0;                     // white, in altitude [m]
  double baro_drift_m = 0.0;                     // Gauss-Markov std [m]
  double baro_drift_time_s = 1.0;                // [s]
  double mag_noise_uT = 0.0;                     // [uT]
  double range_noise_m = 0.0;                    // the rangefinder's [m]
  EkfVector initial_std = EkfVector::Ones();     // per error state, in its unit
};

// The estimator's own keys (sensors.estimator).
struct EstimatorConfig {
  double filter_rate_hz = 100.0;               // covariance propagation; divides the IMU rate [Hz]
  double initial_position_std_m = 0.3;          // the alignment's error at t = 0, per axis [m]
  double initial_velocity_std_m_s = 0.05;       // [m/s]
  double initial_attitude_std_rad = 0.02;       // per axis [rad]
  double gate_sigma = 5.0;                      // innovations beyond this Mahalanobis distance are rejected [-]
  double divergence_position_std_m = 1000.0;    // beyond this the filter reports divergence [m]
  // After this long without a fused fix, a fix that fails the gate resets the position and
  // velocity to it (PX4 EKF2's reset_timeout_max, 7 s): a filter that has drifted, or
  // that rejected a real jump, follows the receiver again instead of refusing it forever [s]
  double gps_reset_timeout_s = 7.0;
  bool fuse_rangefinder = false;               // the range to flat ground at the world's ground height
};
void describe(Binder& b, EstimatorConfig& c);

enum class EkfSensor { gps_position, gps_velocity, baro, mag, range };
inline constexpr int kEkfSensors = 5;

struct EkfState {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d gyro_bias_B_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_B_m_s2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d gps_drift_W_m = Eigen::Vector3d::Zero();
  double baro_drift_m = 0.0;
  EkfMatrix P = EkfMatrix::Identity();
  // The latest bias-corrected IMU sample, and the delta angle and delta velocity (in B)
  // since the last covariance step, which linearises over their means (as PX4's EKF2
  // does with its down-sampled IMU).
  Eigen::Vector3d w_B_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d f_B_m_s2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d delta_angle_B_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d delta_velocity_B_m_s = Eigen::Vector3d::Zero();
  std::array<std::int64_t, kEkfSensors> accepted{}, rejected{};
  std::int64_t gps_resets = 0;  // ekf_reset_to_gps calls
  std::array<double, kEkfSensors> last_nis{};  // each sensor's latest normalised innovation squared [-]
  // Set by a non-finite state or covariance, or (at a correction) a position std beyond
  // divergence_position_std_m.
  bool diverged = false;
};

// The largest standard deviation of the position error over the three axes [m].
double ekf_position_std_m(const EkfState& s);

// The filter at truth plus an alignment error in position, velocity and attitude drawn
// from P0 (9 standard normal deviates), biases and drifts at zero (their true values are
// drawn from the same spreads), so that the start is consistent with P0.
EkfState ekf_start(const RigidBodyState& truth, const EkfNoise& noise, const Eigen::Matrix<double, 9, 1>& deviates);

// The nominal state over one IMU sample of period dt: the gyro and the specific force in
// B as measured, gravity in W.
void ekf_integrate_imu(EkfState& s, const Eigen::Vector3d& gyro_B, const Eigen::Vector3d& accel_B,
                       const Eigen::Vector3d& g_W, double dt_s);
// The covariance over dt at the IMU's means since the last step: P = F P F^T + Q.
void ekf_propagate_covariance(EkfState& s, const EkfNoise& noise, double dt_s);

// The corrections. Each returns whether the innovation passed the gate (a rejected one
// changes nothing but the counters). A GPS fix is measured before it arrives: it is
// compared with the nominal position and velocity at its measurement time (p_then,
// v_then, which the caller keeps), and corrects the errors now, which over the latency
// (0.1 s) differ from those then by less than the fix's noise.
bool ekf_update_gps(EkfState& s, const EkfNoise& noise, const EstimatorConfig& c, const Eigen::Vector3d& p_W_m,
                    const Eigen::Vector3d& v_W_m_s, const Eigen::Vector3d& p_then_W, const Eigen::Vector3d& v_then_W);
// The fix taken as it is (the same arguments as ekf_update_gps): the position and the
// velocity move by the innovation, so that the fix's own would be zero, and their
// covariance becomes the fix's noise, uncorrelated with the other states.
void ekf_reset_to_gps(EkfState& s, const EkfNoise& noise, const Eigen::Vector3d& p_W_m, const Eigen::Vector3d& v_W_m_s,
                      const Eigen::Vector3d& p_then_W, const Eigen::Vector3d& v_then_W);
// The barometer's altitude above W's origin [m].
bool ekf_update_baro(EkfState& s, const EkfNoise& noise, const EstimatorConfig& c, double height_m);
// The magnetometer, calibrated (its soft and hard iron removed), against the Earth's field
// in W that the filter assumes.
bool ekf_update_mag(EkfState& s, const EkfNoise& noise, const EstimatorConfig& c, const Eigen::Vector3d& field_B_uT,
                    const Eigen::Vector3d& earth_W_uT);

// The rangefinder's range along -z_B from its mount p_B to flat ground at ground_z [m]:
// h = (p_z + (R p_B)_z - ground_z) / R_zz. Not fused beyond 60 deg of tilt, where the
// flat-ground model is poor.
bool ekf_update_range(EkfState& s, const EkfNoise& noise, const EstimatorConfig& c, double range_m,
                      const Eigen::Vector3d& p_B_m, double ground_z_m);

// The filter's error against the truth in its own coordinates (p, v, theta): for NEES.
Eigen::Matrix<double, 9, 1> ekf_error(const EkfState& s, const RigidBodyState& truth);

}  // namespace quadsim
