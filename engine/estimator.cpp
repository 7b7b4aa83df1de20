#include "quadsim/engine/estimator.hpp"

#include <cmath>

namespace quadsim {

EstimatorConstants estimator_constants(const SensorsConfig& s, const SiteParams& site, double ground_z_m, double dt_s,
                                       int imu_period_ticks, int filter_period_ticks) {
  EstimatorConstants k;
  EkfNoise& n = k.noise;
  n.gyro_noise_density_rad_s_rthz = s.imu.gyro.noise_density;
  n.gyro_bias_walk_rad_s2_rthz = s.imu.gyro.bias_walk;
  n.accel_noise_density_m_s2_rthz = s.imu.accel.noise_density;
  n.accel_bias_walk_m_s3_rthz = s.imu.accel.bias_walk;
  n.gps_horizontal_noise_m = s.gps.horizontal_noise_m;
  n.gps_vertical_noise_m = s.gps.vertical_noise_m;
  n.gps_horizontal_drift_m = s.gps.horizontal_drift_m;
  n.gps_vertical_drift_m = s.gps.vertical_drift_m;
  n.gps_drift_time_s = s.gps.drift_time_s;
  n.gps_velocity_noise_m_s = s.gps.velocity_noise_m_s;
  // The barometer's pressure errors as altitude errors at the site: dh = -dp / (rho g0).
  const double Pa_per_m = isa_density_kg_m3(site.altitude_m, site.sea_level_pressure_Pa) * kIsaG0_m_s2;
  n.baro_noise_m = s.barometer.noise_Pa / Pa_per_m;
  n.baro_drift_m = s.barometer.drift_Pa / Pa_per_m;
  n.baro_drift_time_s = s.barometer.drift_time_s;
  n.mag_noise_uT = s.magnetometer.noise_uT;
  n.range_noise_m = s.rangefinder.noise_m;
  using I = EkfIndex;
  const EstimatorConfig& c = s.estimator;
  n.initial_std.segment<3>(I::p).setConstant(c.initial_position_std_m);
  n.initial_std.segment<3>(I::v).setConstant(c.initial_velocity_std_m_s);
  n.initial_std.segment<3>(I::theta).setConstant(c.initial_attitude_std_rad);
  n.initial_std.segment<3>(I::bg).setConstant(s.imu.gyro.turn_on_bias);
  n.initial_std.segment<3>(I::ba).setConstant(s.imu.accel.turn_on_bias);
  n.initial_std.segment<2>(I::gps).setConstant(s.gps.horizontal_drift_m);
  n.initial_std[I::gps + 2] = s.gps.vertical_drift_m;
  n.initial_std[I::baro] = n.baro_drift_m;
  k.filter_period_ticks = filter_period_ticks;
  k.filter_period_s = filter_period_ticks * dt_s;
  k.imu_period_s = imu_period_ticks * dt_s;
  k.gps_latency_s = s.gps.latency_s;
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> S(s.magnetometer.soft_iron.data());
  k.soft_iron_inverse = S.inverse();
  k.hard_iron_B_uT = s.magnetometer.hard_iron_B_uT;
  k.rangefinder_p_B_m = s.rangefinder.p_B_m;
  k.ground_z_m = ground_z_m;
  k.earth_field_W_uT =
      earth_field_W_uT(site.declination_deg * kDegToRad, site.inclination_deg * kDegToRad, site.intensity_uT);
  return k;
}

VehicleEstimate start_estimate(const EstimatorConstants& k, const SensorsConfig& sensors, const RigidBodyState& truth,
                               std::uint64_t seed, int vehicle) {
  Eigen::Matrix<double, 9, 1> deviates = Eigen::Matrix<double, 9, 1>::Zero();
  if (sensors.noise) {
    NormalRng rng(sensor_stream_seed(seed, vehicle, SensorStream::estimator_alignment));
    for (double& x : deviates) x = rng();
  }
  VehicleEstimate e;
  e.running = true;
  e.ekf = ekf_start(truth, k.noise, deviates);
  e.history.push_back({0.0, e.ekf.p_W, e.ekf.v_W});
  return e;
}

namespace {

// Keeps the samples a fix measured latency ago can need: the newest at or before then.
void remember(const EstimatorConstants& k, double t_s, VehicleEstimate& e) {
  e.history.push_back({t_s, e.ekf.p_W, e.ekf.v_W});
  while (e.history.size() > 1 && e.history[1].t_s <= t_s - k.gps_latency_s - k.imu_period_s) e.history.pop_front();
}

// A correction moves the remembered trajectory with the state: a fix compared with it
// later sees the errors the filter has left, not those it has corrected since.
// Returns whether the update applied.
template <class Update>
bool correcting_history(VehicleEstimate& e, Update update) {
  const Eigen::Vector3d p_before = e.ekf.p_W, v_before = e.ekf.v_W;
  if (!update()) return false;
  const Eigen::Vector3d dp = e.ekf.p_W - p_before, dv = e.ekf.v_W - v_before;
  for (NominalSample& n : e.history) {
    n.p_W += dp;
    n.v_W += dv;
  }
  return true;
}

const NominalSample& at_or_before(const VehicleEstimate& e, double t_s) {
  const NominalSample* best = &e.history.front();
  for (const NominalSample& n : e.history) {
    if (n.t_s <= t_s + 1e-12) best = &n;
  }
  return *best;
}

}  // namespace

void run_estimator(const EstimatorConstants& k, const EstimatorConfig& c, const SensorReadings& r, std::int64_t tick,
                   double t_s, const Eigen::Vector3d& g_W, const SiteParams& site, VehicleEstimate& e) {
  EkfState& f = e.ekf;
  // A sample at t > 0 measured the step that ends at t (the accelerometer's specific force
  // is the last step's): it moves the state from t - T to t.
  if (r.imu.t_s == t_s) {
    if (tick > 0) {
      ekf_integrate_imu(f, r.imu.gyro_B_rad_s, r.imu.accel_B_m_s2, g_W, k.imu_period_s);
      remember(k, t_s, e);
    } else {
      f.w_B_rad_s = r.imu.gyro_B_rad_s - f.gyro_bias_B_rad_s;
      f.f_B_m_s2 = r.imu.accel_B_m_s2 - f.accel_bias_B_m_s2;
    }
  }
  if (tick > 0 && tick % k.filter_period_ticks == 0) ekf_propagate_covariance(f, k.noise, k.filter_period_s);
  if (r.gps.fix == GpsFix::fix_3d && r.gps.t_s != e.gps_t_s) {
    e.gps_t_s = r.gps.t_s;
    const NominalSample then = at_or_before(e, r.gps.t_s);
    bool fused =
        correcting_history(e, [&] { return ekf_update_gps(f, k.noise, c, r.gps.p_W_m, r.gps.v_W_m_s, then.p_W, then.v_W); });
    // Rejected for too long: the receiver is believed again (PX4's reset to GNSS).
    if (!fused && r.gps.t_s - e.gps_fused_t_s > c.gps_reset_timeout_s) {
      fused = correcting_history(e, [&] {
        ekf_reset_to_gps(f, k.noise, r.gps.p_W_m, r.gps.v_W_m_s, then.p_W, then.v_W);
        return true;
      });
    }
    if (fused) e.gps_fused_t_s = r.gps.t_s;
  }
  if (r.baro.t_s == t_s) {
    correcting_history(e, [&] { return ekf_update_baro(f, k.noise, c, r.baro.altitude_m - site.altitude_m); });
  }
  if (c.fuse_rangefinder && r.range.valid && r.range.t_s == t_s) {
    correcting_history(e, [&] { return ekf_update_range(f, k.noise, c, r.range.range_m, k.rangefinder_p_B_m, k.ground_z_m); });
  }
  if (r.mag.t_s == t_s) {
    // Calibrated as flight software does with its stored soft and hard iron.
    const Eigen::Vector3d calibrated = k.soft_iron_inverse * (r.mag.field_B_uT - k.hard_iron_B_uT);
    correcting_history(e, [&] { return ekf_update_mag(f, k.noise, c, calibrated, k.earth_field_W_uT); });
  }
}

EstimateSample estimate_sample(const EkfState& f) {
  EstimateSample s{f.p_W, f.v_W, euler_from_rotation(f.q_WB.toRotationMatrix()), {}};
  s.three_sigma = 3.0 * f.P.diagonal().head<9>().cwiseSqrt();
  return s;
}

FlightMeasurement estimate_measurement(const VehicleEstimate& e, const SensorReadings& r, double t_s) {
  FlightMeasurement m;
  m.t_s = t_s;
  m.p_W = e.ekf.p_W;
  m.v_W = e.ekf.v_W;
  m.eta = euler_from_rotation(e.ekf.q_WB.toRotationMatrix());
  m.w_B = r.imu.gyro_B_rad_s - e.ekf.gyro_bias_B_rad_s;
  return m;
}

}  // namespace quadsim
