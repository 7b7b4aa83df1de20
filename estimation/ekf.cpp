#include "quadsim/estimation/ekf.hpp"

#include <cmath>

namespace quadsim {

namespace {

using I = EkfIndex;

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return S;
}

// Exp(theta) as a quaternion, theta a rotation vector [rad].
Eigen::Quaterniond exp_map(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  if (angle < 1e-12) return Eigen::Quaterniond(1.0, 0.5 * theta.x(), 0.5 * theta.y(), 0.5 * theta.z()).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, theta / angle));
}

// exp(-dt / tau), and the variance a Gauss-Markov state of stationary std sigma gains over dt.
double decay(double dt_s, double tau_s) { return std::exp(-dt_s / tau_s); }
double gm_variance(double sigma, double phi) { return sigma * sigma * (1.0 - phi * phi); }

void check_finite(EkfState& s) {
  const bool finite = s.P.allFinite() && s.p_W.allFinite() && s.v_W.allFinite() && s.q_WB.coeffs().allFinite();
  if (!finite) s.diverged = true;
}

void check_divergence(EkfState& s, const EstimatorConfig& c) {
  check_finite(s);
  if (ekf_position_std_m(s) > c.divergence_position_std_m) s.diverged = true;
}

// The normalised innovation squared r^T S^-1 r, S = H P H^T + R.
template <int M>
double nis_of(const EkfState& s, const Eigen::Matrix<double, M, 1>& r, const Eigen::Matrix<double, M, I::n>& H,
              const Eigen::Matrix<double, M, M>& R) {
  const Eigen::Matrix<double, M, M> S = H * s.P * H.transpose() + R;
  return r.dot(S.llt().solve(r));
}

// Records the innovation and whether its Mahalanobis distance passes the gate.
bool gate(EkfState& s, EkfSensor sensor, double nis, const EstimatorConfig& c) {
  const auto k = static_cast<std::size_t>(sensor);
  s.last_nis[k] = nis;
  const bool pass = nis <= c.gate_sigma * c.gate_sigma;
  ++(pass ? s.accepted : s.rejected)[k];
  return pass;
}

// The Kalman update for residual r = z - h(x), Jacobian H and noise R, then the error
// injected into the nominal state. P - K (H P), symmetrised: in double precision as
// accurate here as Joseph's form at a twentieth of its cost (m x 19^2, not 2 x 19^3).
template <int M>
void correct(EkfState& s, const Eigen::Matrix<double, M, 1>& r, const Eigen::Matrix<double, M, I::n>& H,
             const Eigen::Matrix<double, M, M>& R, const EstimatorConfig& c) {
  const Eigen::Matrix<double, M, I::n> HP = H * s.P;
  const Eigen::Matrix<double, M, M> S = HP * H.transpose() + R;
  const Eigen::Matrix<double, I::n, M> K = S.llt().solve(HP).transpose();  // P H^T S^-1 (S, P symmetric)
  const EkfVector dx = K * r;
  s.P -= K * HP;
  s.P = 0.5 * (s.P + s.P.transpose());
  s.p_W += dx.segment<3>(I::p);
  s.v_W += dx.segment<3>(I::v);
  s.q_WB = (s.q_WB * exp_map(dx.segment<3>(I::theta))).normalized();
  s.gyro_bias_B_rad_s += dx.segment<3>(I::bg);
  s.accel_bias_B_m_s2 += dx.segment<3>(I::ba);
  s.gps_drift_W_m += dx.segment<3>(I::gps);
  s.baro_drift_m += dx[I::baro];
  check_divergence(s, c);
}

template <int M>
bool gated_update(EkfState& s, EkfSensor sensor, const Eigen::Matrix<double, M, 1>& r,
                  const Eigen::Matrix<double, M, I::n>& H, const Eigen::Matrix<double, M, M>& R,
                  const EstimatorConfig& c) {
  if (!gate(s, sensor, nis_of<M>(s, r, H, R), c)) return false;
  correct<M>(s, r, H, R, c);
  return true;
}

}  // namespace

void describe(Binder& b, EstimatorConfig& c) {
  b(c.filter_rate_hz, {"filter_rate_hz", "Hz", kPositive, "covariance propagation; divides the IMU rate"});
  b(c.initial_position_std_m, {"initial_position_std_m", "m", kNonNegative, "alignment error at t = 0, per axis"});
  b(c.initial_velocity_std_m_s, {"initial_velocity_std_m_s", "m/s", kNonNegative, "per axis"});
  b(c.initial_attitude_std_rad, {"initial_attitude_std_rad", "rad", {0.0, 0.5}, "per axis"});
  b(c.gate_sigma, {"gate_sigma", "-", kPositive, "innovations beyond this Mahalanobis distance are rejected"});
  b(c.divergence_position_std_m,
    {"divergence_position_std_m", "m", kPositive, "a position std beyond this stops the run as diverged"});
  b(c.gps_reset_timeout_s, {"gps_reset_timeout_s", "s", kPositive,
                            "without a fused fix this long, a rejected fix resets position and velocity to it"});
  b(c.fuse_rangefinder, {"fuse_rangefinder", "-", kAny, "fuse the rangefinder as the height above flat ground at "
                                                        "world.ground.height_m"});
}

EkfState ekf_start(const RigidBodyState& truth, const EkfNoise& noise, const Eigen::Matrix<double, 9, 1>& deviates) {
  EkfState s;
  const Eigen::Matrix<double, 9, 1> dx = noise.initial_std.head<9>().cwiseProduct(deviates);
  s.P = noise.initial_std.cwiseProduct(noise.initial_std).asDiagonal();
  s.p_W = truth.p_W + dx.segment<3>(I::p);
  s.v_W = truth.v_W + dx.segment<3>(I::v);
  s.q_WB = (truth.q_WB * exp_map(dx.segment<3>(I::theta))).normalized();
  s.w_B_rad_s = truth.w_B;
  return s;
}

void ekf_integrate_imu(EkfState& s, const Eigen::Vector3d& gyro_B, const Eigen::Vector3d& accel_B,
                       const Eigen::Vector3d& g_W, double dt_s) {
  s.w_B_rad_s = gyro_B - s.gyro_bias_B_rad_s;
  s.f_B_m_s2 = accel_B - s.accel_bias_B_m_s2;
  const Eigen::Vector3d a_W = s.q_WB * s.f_B_m_s2 + g_W;
  s.p_W += s.v_W * dt_s + 0.5 * a_W * dt_s * dt_s;
  s.v_W += a_W * dt_s;
  s.q_WB = (s.q_WB * exp_map(s.w_B_rad_s * dt_s)).normalized();
  s.delta_angle_B_rad += s.w_B_rad_s * dt_s;
  s.delta_velocity_B_m_s += s.f_B_m_s2 * dt_s;
  // The drifts' expected values decay with their correlation times, in the covariance step.
}

void ekf_propagate_covariance(EkfState& s, const EkfNoise& n, double dt_s) {
  const Eigen::Matrix3d R = s.q_WB.toRotationMatrix();
  const Eigen::Matrix3d Id = Eigen::Matrix3d::Identity();
  const double phi_gps = decay(dt_s, n.gps_drift_time_s), phi_baro = decay(dt_s, n.baro_drift_time_s);
  // Sola (2017), eq. 270, to first order in dt, with the Gauss-Markov states added.
  EkfMatrix F = EkfMatrix::Identity();
  F.block<3, 3>(I::p, I::v) = Id * dt_s;
  F.block<3, 3>(I::v, I::theta) = -R * skew(s.delta_velocity_B_m_s);
  F.block<3, 3>(I::v, I::ba) = -R * dt_s;
  F.block<3, 3>(I::theta, I::theta) = exp_map(s.delta_angle_B_rad).toRotationMatrix().transpose();
  F.block<3, 3>(I::theta, I::bg) = -Id * dt_s;
  F.block<3, 3>(I::gps, I::gps) = Id * phi_gps;
  F(I::baro, I::baro) = phi_baro;
  EkfVector q = EkfVector::Zero();
  q.segment<3>(I::v).setConstant(n.accel_noise_density_m_s2_rthz * n.accel_noise_density_m_s2_rthz * dt_s);
  q.segment<3>(I::theta).setConstant(n.gyro_noise_density_rad_s_rthz * n.gyro_noise_density_rad_s_rthz * dt_s);
  q.segment<3>(I::bg).setConstant(n.gyro_bias_walk_rad_s2_rthz * n.gyro_bias_walk_rad_s2_rthz * dt_s);
  q.segment<3>(I::ba).setConstant(n.accel_bias_walk_m_s3_rthz * n.accel_bias_walk_m_s3_rthz * dt_s);
  q.segment<2>(I::gps).setConstant(gm_variance(n.gps_horizontal_drift_m, phi_gps));
  q[I::gps + 2] = gm_variance(n.gps_vertical_drift_m, phi_gps);
  q[I::baro] = gm_variance(n.baro_drift_m, phi_baro);
  s.P = F * s.P * F.transpose();
  s.P.diagonal() += q;
  s.P = 0.5 * (s.P + s.P.transpose());
  s.gps_drift_W_m *= phi_gps;
  s.baro_drift_m *= phi_baro;
  s.delta_angle_B_rad.setZero();
  s.delta_velocity_B_m_s.setZero();
  check_finite(s);
}

bool ekf_update_gps(EkfState& s, const EkfNoise& n, const EstimatorConfig& c, const Eigen::Vector3d& p_W_m,
                    const Eigen::Vector3d& v_W_m_s, const Eigen::Vector3d& p_then_W, const Eigen::Vector3d& v_then_W) {
  // h = p + drift and v, at the fix's time.
  Eigen::Matrix<double, 6, 1> r;
  r.head<3>() = p_W_m - (p_then_W + s.gps_drift_W_m);
  r.tail<3>() = v_W_m_s - v_then_W;
  Eigen::Matrix<double, 6, I::n> H = Eigen::Matrix<double, 6, I::n>::Zero();
  H.block<3, 3>(0, I::p).setIdentity();
  H.block<3, 3>(0, I::gps).setIdentity();
  H.block<3, 3>(3, I::v).setIdentity();
  Eigen::Matrix<double, 6, 1> variance;
  variance << n.gps_horizontal_noise_m * n.gps_horizontal_noise_m, n.gps_horizontal_noise_m * n.gps_horizontal_noise_m,
      n.gps_vertical_noise_m * n.gps_vertical_noise_m, Eigen::Vector3d::Constant(n.gps_velocity_noise_m_s * n.gps_velocity_noise_m_s);
  const Eigen::Matrix<double, 6, 6> R = variance.asDiagonal();
  // Position and velocity are gated and counted apart, and fused together when both pass.
  const auto passes = [&](int row, EkfSensor sensor) {
    const Eigen::Vector3d ri = r.segment<3>(row);
    const Eigen::Matrix<double, 3, I::n> Hi = H.middleRows<3>(row);
    const Eigen::Matrix3d Ri = R.block<3, 3>(row, row);
    return gate(s, sensor, nis_of<3>(s, ri, Hi, Ri), c);
  };
  const bool position = passes(0, EkfSensor::gps_position), velocity = passes(3, EkfSensor::gps_velocity);
  if (!position || !velocity) return false;
  correct<6>(s, r, H, R, c);
  return true;
}

void ekf_reset_to_gps(EkfState& s, const EkfNoise& n, const Eigen::Vector3d& p_W_m, const Eigen::Vector3d& v_W_m_s,
                      const Eigen::Vector3d& p_then_W, const Eigen::Vector3d& v_then_W) {
  s.p_W += p_W_m - (p_then_W + s.gps_drift_W_m);
  s.v_W += v_W_m_s - v_then_W;
  for (const int block : {I::p, I::v}) {
    s.P.middleRows<3>(block).setZero();
    s.P.middleCols<3>(block).setZero();
  }
  const double h2 = n.gps_horizontal_noise_m * n.gps_horizontal_noise_m;
  s.P.diagonal().segment<3>(I::p) = Eigen::Vector3d(h2, h2, n.gps_vertical_noise_m * n.gps_vertical_noise_m);
  s.P.diagonal().segment<3>(I::v).setConstant(n.gps_velocity_noise_m_s * n.gps_velocity_noise_m_s);
  ++s.gps_resets;
  check_finite(s);
}

bool ekf_update_baro(EkfState& s, const EkfNoise& n, const EstimatorConfig& c, double height_m) {
  const Eigen::Matrix<double, 1, 1> r(height_m - (s.p_W.z() + s.baro_drift_m));
  Eigen::Matrix<double, 1, I::n> H = Eigen::Matrix<double, 1, I::n>::Zero();
  H(0, I::p + 2) = 1.0;
  H(0, I::baro) = 1.0;
  const Eigen::Matrix<double, 1, 1> R(n.baro_noise_m * n.baro_noise_m);
  return gated_update<1>(s, EkfSensor::baro, r, H, R, c);
}

bool ekf_update_mag(EkfState& s, const EkfNoise& n, const EstimatorConfig& c, const Eigen::Vector3d& field_B_uT,
                    const Eigen::Vector3d& earth_W_uT) {
  // h = R_WB^T B_W; with R_WB = R_nom Exp(dtheta), dh/dtheta = [R_nom^T B_W]x.
  const Eigen::Vector3d predicted = s.q_WB.conjugate() * earth_W_uT;
  const Eigen::Vector3d r = field_B_uT - predicted;
  Eigen::Matrix<double, 3, I::n> H = Eigen::Matrix<double, 3, I::n>::Zero();
  H.block<3, 3>(0, I::theta) = skew(predicted);
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity() * n.mag_noise_uT * n.mag_noise_uT;
  return gated_update<3>(s, EkfSensor::mag, r, H, R, c);
}

bool ekf_update_range(EkfState& s, const EkfNoise& n, const EstimatorConfig& c, double range_m,
                      const Eigen::Vector3d& p_B_m, double ground_z_m) {
  const Eigen::Matrix3d R_nom = s.q_WB.toRotationMatrix();
  const double cos_tilt = R_nom(2, 2);
  if (cos_tilt < 0.5) return false;
  // With R = R_nom Exp(dtheta): R_zz = c0 - u^T [e_z]x dtheta and (R p_B)_z = a0 - u^T [p_B]x
  // dtheta, u = R_nom^T e_z (up, in B); h = a / c, so dh = (da c - a dc) / c^2.
  const Eigen::Vector3d u = R_nom.row(2).transpose();
  const double a = s.p_W.z() + (R_nom * p_B_m).z() - ground_z_m;
  const Eigen::RowVector3d da = -u.transpose() * skew(p_B_m), dc = -u.transpose() * skew(Eigen::Vector3d::UnitZ());
  const Eigen::Matrix<double, 1, 1> r(range_m - a / cos_tilt);
  Eigen::Matrix<double, 1, I::n> H = Eigen::Matrix<double, 1, I::n>::Zero();
  H(0, I::p + 2) = 1.0 / cos_tilt;
  H.block<1, 3>(0, I::theta) = (da * cos_tilt - a * dc) / (cos_tilt * cos_tilt);
  const Eigen::Matrix<double, 1, 1> R(n.range_noise_m * n.range_noise_m);
  return gated_update<1>(s, EkfSensor::range, r, H, R, c);
}

double ekf_position_std_m(const EkfState& s) { return std::sqrt(s.P.diagonal().segment<3>(I::p).maxCoeff()); }

Eigen::Matrix<double, 9, 1> ekf_error(const EkfState& s, const RigidBodyState& truth) {
  Eigen::Matrix<double, 9, 1> e;
  e.segment<3>(0) = truth.p_W - s.p_W;
  e.segment<3>(3) = truth.v_W - s.v_W;
  // truth = estimate (x) Exp(dtheta): dtheta = Log(estimate^-1 truth).
  const Eigen::AngleAxisd d(s.q_WB.conjugate() * truth.q_WB);
  e.segment<3>(6) = d.angle() * d.axis();
  return e;
}

}  // namespace quadsim
