#include "quadsim/sitl/px4.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <numbers>

namespace quadsim {

namespace {

static_assert(std::endian::native == std::endian::little, "MAVLink payloads are little-endian");

// A payload in wire order, field by field (the longest message is 81 bytes).
class Writer {
 public:
  template <class T>
  Writer& operator<<(T value) {
    std::memcpy(bytes_.data() + size_, &value, sizeof value);
    size_ += sizeof value;
    return *this;
  }
  template <class T, int N>
  Writer& operator<<(const Eigen::Matrix<T, N, 1>& v) {
    for (int i = 0; i < N; ++i) *this << v[i];
    return *this;
  }
  std::vector<std::uint8_t> bytes() const { return {bytes_.begin(), bytes_.begin() + static_cast<std::ptrdiff_t>(size_)}; }

 private:
  std::array<std::uint8_t, 96> bytes_{};
  std::size_t size_ = 0;
};

template <class T>
T read_at(const std::vector<std::uint8_t>& bytes, std::size_t at) {
  T value;
  std::memcpy(&value, bytes.data() + at, sizeof value);
  return value;
}

// FRD is B with y and z reversed; NED is W's y, x, -z (W: x east, y north, z up).
Eigen::Vector3d frd_from_B(const Eigen::Vector3d& v_B) { return {v_B.x(), -v_B.y(), -v_B.z()}; }
Eigen::Vector3d ned_from_W(const Eigen::Vector3d& v_W) { return {v_W.y(), v_W.x(), -v_W.z()}; }

std::int16_t centi(double v) {
  return static_cast<std::int16_t>(std::clamp(std::lround(100.0 * v), -32767L, 32767L));
}

}  // namespace

std::uint64_t px4_time_usec(double t_s) { return static_cast<std::uint64_t>(std::llround(t_s * 1e6)); }

std::vector<std::uint8_t> payload(const HilSensor& m) {
  Writer w;
  w << m.time_usec << m.accel_FRD_m_s2 << m.gyro_FRD_rad_s << m.mag_FRD_gauss << m.abs_pressure_hPa
    << m.diff_pressure_hPa << m.pressure_alt_m << m.temperature_degC << m.fields_updated << m.id;
  return w.bytes();
}

std::vector<std::uint8_t> payload(const HilGps& m) {
  Writer w;
  w << m.time_usec << m.lat_degE7 << m.lon_degE7 << m.alt_mm << m.eph_cm << m.epv_cm << m.vel_cm_s << m.vn_cm_s
    << m.ve_cm_s << m.vd_cm_s << m.cog_cdeg << m.fix_type << m.satellites_visible << m.id << m.yaw_cdeg;
  return w.bytes();
}

std::vector<std::uint8_t> payload(const HilStateQuaternion& m) {
  Writer w;
  w << m.time_usec << m.q_NED_FRD_wxyz << m.w_FRD_rad_s << m.lat_degE7 << m.lon_degE7 << m.alt_mm << m.v_NED_cm_s
    << m.ind_airspeed_cm_s << m.true_airspeed_cm_s << m.accel_FRD_mG;
  return w.bytes();
}

std::vector<std::uint8_t> payload(const RcChannels& m) {
  Writer w;
  w << m.time_boot_ms;
  for (std::uint16_t c : m.channels_us) w << c;
  w << m.chancount << m.rssi;
  return w.bytes();
}

std::vector<std::uint8_t> heartbeat_payload() {
  Writer w;
  // custom_mode, type MAV_TYPE_GENERIC, autopilot MAV_AUTOPILOT_INVALID, base_mode,
  // system_status MAV_STATE_ACTIVE, mavlink_version 3.
  w << std::uint32_t{0} << std::uint8_t{0} << std::uint8_t{8} << std::uint8_t{0} << std::uint8_t{4} << std::uint8_t{3};
  return w.bytes();
}

std::optional<HilActuatorControls> decode_hil_actuator_controls(const std::vector<std::uint8_t>& p) {
  if (p.size() < 81) return std::nullopt;  // MavlinkReader restores the full length; anything shorter is not one
  HilActuatorControls m;
  m.time_usec = read_at<std::uint64_t>(p, 0);
  m.flags = read_at<std::uint64_t>(p, 8);
  for (std::size_t i = 0; i < m.controls.size(); ++i) {
    m.controls[i] = read_at<float>(p, 16 + 4 * i);
    if (!std::isfinite(m.controls[i])) return std::nullopt;
  }
  m.mode = p[80];
  return m;
}

HilSensor px4_hil_sensor(double t_s, const SensorReadings& s, bool fresh_mag, bool fresh_baro) {
  HilSensor m;
  m.time_usec = px4_time_usec(t_s);
  m.accel_FRD_m_s2 = frd_from_B(s.imu.accel_B_m_s2).cast<float>();
  m.gyro_FRD_rad_s = frd_from_B(s.imu.gyro_B_rad_s).cast<float>();
  m.mag_FRD_gauss = (frd_from_B(s.mag.field_B_uT) * 0.01).cast<float>();  // 1 G = 100 uT
  m.abs_pressure_hPa = static_cast<float>(s.baro.pressure_Pa / 100.0);
  m.pressure_alt_m = static_cast<float>(s.baro.altitude_m);
  m.temperature_degC = static_cast<float>(s.baro.temperature_K - 273.15);
  m.fields_updated = kPx4Accel | kPx4Gyro | (fresh_mag ? kPx4Mag : 0U) | (fresh_baro ? kPx4Baro : 0U);
  return m;
}

HilGps px4_hil_gps(double t_s, const GpsReading& g) {
  HilGps m;
  m.time_usec = px4_time_usec(t_s);
  m.fix_type = static_cast<std::uint8_t>(g.fix);
  m.satellites_visible = static_cast<std::uint8_t>(std::clamp<std::int64_t>(g.satellites, 0, 255));
  if (g.fix == GpsFix::none) return m;
  m.lat_degE7 = static_cast<std::int32_t>(std::llround(g.latitude_deg * 1e7));
  m.lon_degE7 = static_cast<std::int32_t>(std::llround(g.longitude_deg * 1e7));
  m.alt_mm = static_cast<std::int32_t>(std::llround(g.altitude_m * 1e3));
  m.eph_cm = static_cast<std::uint16_t>(std::clamp(std::lround(100.0 * g.horizontal_accuracy_m), 0L, 65534L));
  m.epv_cm = static_cast<std::uint16_t>(std::clamp(std::lround(100.0 * g.vertical_accuracy_m), 0L, 65534L));
  const Eigen::Vector3d v_NED = ned_from_W(g.v_W_m_s);
  m.vn_cm_s = centi(v_NED.x()), m.ve_cm_s = centi(v_NED.y()), m.vd_cm_s = centi(v_NED.z());
  m.vel_cm_s = static_cast<std::uint16_t>(std::min(std::lround(100.0 * v_NED.head<2>().norm()), 65534L));
  const double cog_deg = std::atan2(v_NED.y(), v_NED.x()) * 180.0 / std::numbers::pi;
  m.cog_cdeg = static_cast<std::uint16_t>(std::lround(100.0 * (cog_deg < 0.0 ? cog_deg + 360.0 : cog_deg)) % 36000);
  return m;
}

HilStateQuaternion px4_hil_state(double t_s, const SensorReadings& s, const Geodetic& origin) {
  const RigidBodyState& truth = s.truth.state;
  // q_NED,FRD = q_NED,W q_WB q_B,FRD: half turns that swap x and y and reverse z, and
  // that reverse y and z.
  Eigen::Matrix3d R_NED_W;
  R_NED_W << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  Eigen::Quaterniond q = Eigen::Quaterniond(R_NED_W) * truth.q_WB * Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0);
  if (q.w() < 0.0) q.coeffs() *= -1.0;
  HilStateQuaternion m;
  m.time_usec = px4_time_usec(t_s);
  m.q_NED_FRD_wxyz = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()).cast<float>();
  m.w_FRD_rad_s = frd_from_B(truth.w_B).cast<float>();
  const Eigen::Vector3d v_NED = ned_from_W(truth.v_W);
  m.v_NED_cm_s = {centi(v_NED.x()), centi(v_NED.y()), centi(v_NED.z())};
  const Geodetic at = geodetic_from_enu(truth.p_W, origin);
  m.lat_degE7 = static_cast<std::int32_t>(std::llround(at.latitude_rad * 180.0 / std::numbers::pi * 1e7));
  m.lon_degE7 = static_cast<std::int32_t>(std::llround(at.longitude_rad * 180.0 / std::numbers::pi * 1e7));
  m.alt_mm = static_cast<std::int32_t>(std::llround(at.height_m * 1e3));
  const Eigen::Vector3d f_FRD_mG = frd_from_B(s.imu.accel_B_m_s2) / 9.80665 * 1000.0;
  m.accel_FRD_mG = {static_cast<std::int16_t>(std::lround(f_FRD_mG.x())), static_cast<std::int16_t>(std::lround(f_FRD_mG.y())),
                    static_cast<std::int16_t>(std::lround(f_FRD_mG.z()))};
  return m;
}

RotorVector rotor_speeds_from_controls(const HilActuatorControls& m, double w_max_rad_s) {
  RotorVector w = RotorVector::Zero();
  for (std::size_t k = 0; k < 4; ++k) {
    w[kPx4MotorRotor[k] - 1] = std::clamp(static_cast<double>(m.controls[k]), 0.0, 1.0) * w_max_rad_s;
  }
  return w;
}

}  // namespace quadsim
