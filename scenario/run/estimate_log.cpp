#include "quadsim/scenario/run/estimate_log.hpp"

namespace quadsim {

std::string estimate_file_name(const SimModel& model, int vehicle) {
  return "estimate" + vehicle_file_suffix(model, vehicle) + ".csv";
}

// The estimate in telemetry.csv's names with _est, and three standard deviations of
// each error state (the attitude's are its body-frame rotation vector's).
const char* estimate_columns() {
  return "t,x_est,y_est,z_est,vx_est,vy_est,vz_est,phi_est,theta_est,psi_est,"
         "x_3sigma,y_3sigma,z_3sigma,vx_3sigma,vy_3sigma,vz_3sigma,rot_x_3sigma,rot_y_3sigma,rot_z_3sigma,"
         "gyro_bias_x,gyro_bias_y,gyro_bias_z,accel_bias_x,accel_bias_y,accel_bias_z";
}

std::int64_t EstimateWriter::observe(const SimModel&, const SimData& data) {
  const EkfState& f = data.estimate[static_cast<std::size_t>(vehicle_)].ekf;
  const EstimateSample e = estimate_sample(f);
  line_.clear();
  append_number(line_, data.t_s);
  const auto add = [this](double v) {
    line_ += ',';
    append_number(line_, v);
  };
  for (int i = 0; i < 3; ++i) add(e.p_W[i]);
  for (int i = 0; i < 3; ++i) add(e.v_W[i]);
  for (int i = 0; i < 3; ++i) add(e.eta[i]);
  for (int i = 0; i < 9; ++i) add(e.three_sigma[i]);
  for (int i = 0; i < 3; ++i) add(f.gyro_bias_B_rad_s[i]);
  for (int i = 0; i < 3; ++i) add(f.accel_bias_B_m_s2[i]);
  line_ += '\n';
  csv_.append(line_);
  return (data.tick / period_ticks_ + 1) * period_ticks_;
}

}  // namespace quadsim
