#pragma once
// The estimator in the tick (docs/estimation.md): a vehicle whose controller reads
// `measurement: estimate` carries an error-state EKF (estimation/ekf.hpp), fed at each
// of its sensors' samples: the IMU propagates it, the GPS, barometer and magnetometer
// correct it. The filter's noise model is the vehicle's own sensor configuration.

#include <cstdint>
#include <deque>

#include "quadsim/controllers/interface.hpp"
#include "quadsim/engine/sensors.hpp"
#include "quadsim/estimation/ekf.hpp"
#include "quadsim/models/earth.hpp"

namespace quadsim {

// What make_model derives for a vehicle's estimator, once.
struct EstimatorConstants {
  EkfNoise noise;
  int filter_period_ticks = 1;  // covariance steps [ticks]
  double filter_period_s = 0.0;
  double imu_period_s = 0.0;
  double gps_latency_s = 0.0;
  Eigen::Matrix3d soft_iron_inverse = Eigen::Matrix3d::Identity();  // with the hard iron, calibrates the magnetometer
  Eigen::Vector3d hard_iron_B_uT = Eigen::Vector3d::Zero();
  Eigen::Vector3d earth_field_W_uT = Eigen::Vector3d::Zero();       // the field the filter assumes (no anomalies)
  Eigen::Vector3d rangefinder_p_B_m = Eigen::Vector3d::Zero();      // its mount [m]
  double ground_z_m = 0.0;                                          // the flat ground it assumes [m]
};

// The filter's noise model and initial spread from the sensors it fuses, at the site.
EstimatorConstants estimator_constants(const SensorsConfig& sensors, const SiteParams& site, double ground_z_m,
                                       double dt_s, int imu_period_ticks, int filter_period_ticks);

// The filter's nominal position and velocity at one IMU sample.
struct NominalSample {
  double t_s = 0.0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
};

// A vehicle's filter, which fix it used last, and its nominal states over the GPS's
// latency (at most latency / IMU period + 2 samples), to compare late fixes with.
struct VehicleEstimate {
  bool running = false;  // false: the vehicle does not fly on the estimate, and this slot is empty
  EkfState ekf;
  double gps_t_s = -1.0;        // the last fix seen (its measurement time) [s]
  double gps_fused_t_s = 0.0;   // the last fix fused or reset to, else the start (its measurement time) [s]
  std::deque<NominalSample> history;
};

// What the filter believes at an instant, as estimate.csv and the plots show it.
struct EstimateSample {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  // [m/s]
  EulerAngles eta = EulerAngles::Zero();          // ZYX of the estimated attitude [rad]
  // Three standard deviations of the position, velocity and attitude errors (the last the
  // body-frame rotation vector's) [m], [m/s], [rad].
  Eigen::Matrix<double, 9, 1> three_sigma = Eigen::Matrix<double, 9, 1>::Zero();
};
EstimateSample estimate_sample(const EkfState& f);

// The filter at t = 0: truth plus an alignment error drawn from its own stream of the
// seed (none with the sensors' noise off).
VehicleEstimate start_estimate(const EstimatorConstants& k, const SensorsConfig& sensors, const RigidBodyState& truth,
                               std::uint64_t seed, int vehicle);

// Feeds the readings sampled at this tick: IMU integration, the covariance step when due,
// then the fixes. g_W is gravity.
void run_estimator(const EstimatorConstants& k, const EstimatorConfig& c, const SensorReadings& r, std::int64_t tick,
                   double t_s, const Eigen::Vector3d& g_W, const SiteParams& site, VehicleEstimate& e);

// What the controller sees from the filter: its position, velocity and attitude, and the
// gyro less its estimated bias.
FlightMeasurement estimate_measurement(const VehicleEstimate& e, const SensorReadings& r, double t_s);

}  // namespace quadsim
