#include "quadsim/engine/faults.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "quadsim/fields/config_error.hpp"

namespace quadsim {

namespace {

constexpr FieldInfo rotor_info() {
  return {"rotor", "-", {1.0, 64.0}, "which rotor, 1..N in the layout's order (docs/conventions.md)", Presence::required};
}

}  // namespace

void describe(Binder& b, RotorStop& f) { b(f.rotor, rotor_info()); }

void describe(Binder& b, RotorThrustLoss& f) {
  b(f.rotor, rotor_info());
  b(f.fraction, {"fraction", "-", {0.0, 1.0}, "of the thrust and drag torque lost; 1: the propeller is gone",
                 Presence::required});
}

void describe(Binder& b, RotorStuck& f) { b(f.rotor, rotor_info()); }

void describe(Binder& b, ImuBiasStep& f) {
  b(f.gyro_B_rad_s, {"gyro_B_rad_s", "rad/s", kAny, "added to the gyro's bias, body frame"});
  b(f.accel_B_m_s2, {"accel_B_m_s2", "m/s^2", kAny, "added to the accelerometer's bias, body frame"});
}

void describe(Binder& b, ImuScale& f) {
  b(f.gyro_error, {"gyro_error", "-", {-0.9, 10.0}, "the gyro reads (1 + this) times the rate"});
  b(f.accel_error, {"accel_error", "-", {-0.9, 10.0}, "the accelerometer reads (1 + this) times the specific force"});
}

void describe(Binder& b, ImuSaturation& f) {
  b(f.gyro_range_rad_s, {"gyro_range_rad_s", "rad/s", kNonNegative, "the gyro clips to +-this; 0: its own range"});
  b(f.accel_range_m_s2, {"accel_range_m_s2", "m/s^2", kNonNegative, "the accelerometer clips to +-this; 0: its own"});
}

void describe(Binder& b, ImuVibration& f) {
  b(f.frequency_hz, {"frequency_hz", "Hz", kPositive, "f of A sin(2 pi f t), t from the fault's start"});
  b(f.accel_amplitude_B_m_s2, {"accel_amplitude_B_m_s2", "m/s^2", kNonNegative, "A per body axis, accelerometer"});
  b(f.gyro_amplitude_B_rad_s, {"gyro_amplitude_B_rad_s", "rad/s", kNonNegative, "A per body axis, gyro"});
}

void describe(Binder& b, BaroDrift& f) {
  b(f.rate_Pa_s, {"rate_Pa_s", "Pa/s", kAny, "the pressure's drift from the fault's start (-12 Pa is about +1 m)",
                  Presence::required});
}

void describe(Binder& b, MagInterference& f) {
  b(f.field_B_uT, {"field_B_uT", "uT", kAny, "added to what the magnetometer reads, body frame", Presence::required});
}

void describe(Binder& b, GpsJump& f) {
  b(f.offset_W_m, {"offset_W_m", "m", kAny, "added to every fix measured while active, world frame",
                   Presence::required});
}

void describe(Binder& b, GpsDrift& f) {
  b(f.rate_W_m_s, {"rate_W_m_s", "m/s", kAny, "the fixes walk away at this velocity, world frame", Presence::required});
}

void describe(Binder& b, GpsDegraded& f) {
  b(f.satellites, {"satellites", "-", {0.0, 64.0}, "reported with each fix"});
  b(f.accuracy_factor, {"accuracy_factor", "-", {1.0, 1000.0}, "the noise, the drift and the reported accuracy grow by this"});
}

void describe(Binder& b, BatteryCellFailure& f) {
  b(f.cells_lost, {"cells_lost", "-", {1.0, 63.0}, "cells gone from the series string; fewer than the pack has"});
  b(f.resistance_Ohm, {"resistance_Ohm", "Ohm", kNonNegative, "added to the pack's series resistance"});
}

void describe(Binder& b, BatteryCapacityLoss& f) {
  b(f.fraction, {"fraction", "-", {0.0, 1.0}, "of the charge held, lost when the fault begins", Presence::required});
}

void describe(Binder& b, FaultTiming& t) {
  b(t.at_s, {"at_s", "s", kNonNegative, "the earliest start (default 0)"});
  b(t.min_altitude_m, {"min_altitude_m", "m", kAny, "and not before the vehicle's z_W reaches this"});
  b(t.min_distance_m, {"min_distance_m", "m", kNonNegative, "and not before it has flown this far (path length)"});
  b(t.end_s, {"end_s", "s", {0.0, kInf, true, false, false}, "active until here, > at_s (default: the run's end)"});
}

namespace {

std::string vector_text(const Eigen::Vector3d& v) {
  std::string out(1, '(');  // appended, not "(" + ...: GCC 12's -Wrestrict misfires on that
  out += number_text(v.x()) + ", " + number_text(v.y()) + ", " + number_text(v.z());
  return out += ')';
}

std::string label(const RotorStop& f) { return "rotor " + std::to_string(f.rotor) + " stopped"; }
std::string label(const RotorThrustLoss& f) {
  return "rotor " + std::to_string(f.rotor) + " lost " + number_text(100.0 * f.fraction) + " % of its thrust";
}
std::string label(const RotorStuck& f) { return "rotor " + std::to_string(f.rotor) + " stuck"; }
std::string label(const ImuStuck&) { return "IMU stuck"; }
std::string label(const ImuBiasStep& f) {
  return "IMU bias step, gyro " + vector_text(f.gyro_B_rad_s) + " rad/s, accel " + vector_text(f.accel_B_m_s2) + " m/s^2";
}
std::string label(const ImuScale& f) {
  return "IMU scale error, gyro " + number_text(f.gyro_error) + ", accel " + number_text(f.accel_error);
}
std::string label(const ImuSaturation& f) {
  return "IMU range cut to " + number_text(f.gyro_range_rad_s) + " rad/s, " + number_text(f.accel_range_m_s2) + " m/s^2";
}
std::string label(const ImuVibration& f) { return "IMU vibration at " + number_text(f.frequency_hz) + " Hz"; }
std::string label(const BaroStuck&) { return "barometer stuck"; }
std::string label(const BaroDrift& f) { return "barometer drift " + number_text(f.rate_Pa_s) + " Pa/s"; }
std::string label(const MagInterference& f) { return "magnetic interference " + vector_text(f.field_B_uT) + " uT"; }
std::string label(const GpsLoss&) { return "GPS fix lost"; }
std::string label(const GpsJump& f) { return "GPS jump " + vector_text(f.offset_W_m) + " m"; }
std::string label(const GpsDrift& f) { return "GPS drift " + vector_text(f.rate_W_m_s) + " m/s"; }
std::string label(const GpsDegraded& f) {
  return "GPS degraded, " + std::to_string(f.satellites) + " satellites, accuracy x" + number_text(f.accuracy_factor);
}
std::string label(const RangefinderDropout&) { return "rangefinder dropout"; }
std::string label(const RangefinderStuckMax&) { return "rangefinder stuck at its maximum"; }
std::string label(const BatteryCellFailure& f) {
  return std::to_string(f.cells_lost) + (f.cells_lost == 1 ? " battery cell" : " battery cells") + " failed";
}
std::string label(const BatteryCapacityLoss& f) {
  return "battery lost " + number_text(100.0 * f.fraction) + " % of its charge";
}

}  // namespace

std::string fault_label(const FaultKind& kind) {
  return std::visit([](const auto& k) { return label(k); }, kind);
}

std::optional<std::string_view> fault_sensor(const FaultKind& kind) {
  return std::visit(
      [](const auto& k) -> std::optional<std::string_view> {
        if constexpr (requires { k.sensor; }) return k.sensor;
        return std::nullopt;
      },
      kind);
}

std::optional<std::int64_t> fault_rotor(const FaultKind& kind) {
  return std::visit(
      [](const auto& k) -> std::optional<std::int64_t> {
        if constexpr (requires { k.rotor; }) return k.rotor;
        return std::nullopt;
      },
      kind);
}

void validate(const Fault& f, const AirframeParams& airframe) {
  const std::optional<std::int64_t> rotor = fault_rotor(f.kind);
  const int count = rotor_count(airframe.layout);
  if (rotor && (*rotor < 1 || *rotor > count)) {
    throw ConfigError(FieldPath() / "rotor", "must be a rotor of the vehicle's " + std::string(name_of(airframe.layout)) +
                                                 " layout, 1.." + std::to_string(count) + " (got " +
                                                 std::to_string(*rotor) + ")");
  }
  if (const auto* cells = std::get_if<BatteryCellFailure>(&f.kind)) {
    if (!airframe.battery) throw ConfigError(FieldPath() / "kind", "battery_cell_failure needs airframe.battery");
    if (cells->cells_lost >= airframe.battery->cells) {
      throw ConfigError(FieldPath() / "cells_lost", "must be fewer than the pack's " +
                                                        std::to_string(airframe.battery->cells) + " cells (got " +
                                                        std::to_string(cells->cells_lost) + ")");
    }
  }
  if (std::holds_alternative<BatteryCapacityLoss>(f.kind) && !airframe.battery) {
    throw ConfigError(FieldPath() / "kind", "battery_capacity_loss needs airframe.battery");
  }
  if (!(f.timing.end_s > f.timing.at_s)) {
    throw ConfigError(FieldPath() / "end_s", "must be > at_s " + number_text(f.timing.at_s) + " (got " +
                                                 number_text(f.timing.end_s) + ")");
  }
}

namespace {

bool conditions_hold(const FaultTiming& t, double t_s, const RigidBodyState& state, const FaultOdometer& odometer) {
  if (t_s < t.at_s) return false;
  if (t.min_altitude_m && state.p_W.z() < *t.min_altitude_m) return false;
  return !t.min_distance_m || odometer.distance_m >= *t.min_distance_m;
}

std::size_t rotor_index(const FaultKind& kind) { return static_cast<std::size_t>(*fault_rotor(kind) - 1); }

}  // namespace

void update_faults(std::span<const Fault> all, std::span<const int> faults, double t_s, const RigidBodyState& state,
                   const RotorVector& w_rad_s, FaultOdometer& odometer, std::span<FaultState> states) {
  odometer.distance_m += (state.p_W - odometer.last_p_W_m).norm();
  odometer.last_p_W_m = state.p_W;
  for (const int i : faults) {
    const Fault& f = all[static_cast<std::size_t>(i)];
    FaultState& s = states[static_cast<std::size_t>(i)];
    if (s.ended_s) continue;
    if (s.began_s && t_s >= f.timing.end_s) {
      s.ended_s = t_s;
    } else if (!s.began_s && t_s < f.timing.end_s && conditions_hold(f.timing, t_s, state, odometer)) {
      s.began_s = t_s;
      if (std::holds_alternative<RotorStuck>(f.kind)) s.held_rad_s = w_rad_s[static_cast<Eigen::Index>(rotor_index(f.kind))];
    }
  }
}

RotorFaults rotor_faults(std::span<const Fault> all, std::span<const int> faults, std::span<const FaultState> states,
                         const RotorVector& w_cmd_rad_s) {
  RotorFaults out{w_cmd_rad_s, RotorVector::Ones()};
  for (const int i : faults) {
    const FaultState& s = states[static_cast<std::size_t>(i)];
    if (!s.active()) continue;
    const FaultKind& kind = all[static_cast<std::size_t>(i)].kind;
    if (!fault_rotor(kind)) continue;
    const auto r = static_cast<Eigen::Index>(rotor_index(kind));
    if (std::holds_alternative<RotorStop>(kind)) out.w_drive_rad_s[r] = 0.0;
    if (std::holds_alternative<RotorStuck>(kind)) out.w_drive_rad_s[r] = s.held_rad_s;
    if (const auto* loss = std::get_if<RotorThrustLoss>(&kind)) out.thrust_factor[r] *= 1.0 - loss->fraction;
  }
  return out;
}

namespace {

// The smaller of two full scales, 0 meaning none.
double tighter(double range, double fault_range) {
  return range == 0.0 || (fault_range != 0.0 && fault_range < range) ? fault_range : range;
}

// One active fault's effect on the sensors, since_s into it [s].
struct SensorEffect {
  SensorFaults& out;
  double since_s;
  void operator()(const ImuStuck&) const { out.imu_stuck = true; }
  void operator()(const ImuBiasStep& f) const {
    out.gyro_bias_B_rad_s += f.gyro_B_rad_s;
    out.accel_bias_B_m_s2 += f.accel_B_m_s2;
  }
  void operator()(const ImuScale& f) const {
    out.gyro_scale *= 1.0 + f.gyro_error;
    out.accel_scale *= 1.0 + f.accel_error;
  }
  void operator()(const ImuSaturation& f) const {
    out.gyro_range_rad_s = tighter(out.gyro_range_rad_s, f.gyro_range_rad_s);
    out.accel_range_m_s2 = tighter(out.accel_range_m_s2, f.accel_range_m_s2);
  }
  void operator()(const ImuVibration& f) const {
    const double s = std::sin(2.0 * std::numbers::pi * f.frequency_hz * since_s);
    out.gyro_bias_B_rad_s += s * f.gyro_amplitude_B_rad_s;
    out.accel_bias_B_m_s2 += s * f.accel_amplitude_B_m_s2;
  }
  void operator()(const BaroStuck&) const { out.baro_stuck = true; }
  void operator()(const BaroDrift& f) const { out.baro_offset_Pa += f.rate_Pa_s * since_s; }
  void operator()(const MagInterference& f) const { out.mag_offset_B_uT += f.field_B_uT; }
  void operator()(const GpsLoss&) const { out.gps_lost = true; }
  void operator()(const GpsJump& f) const { out.gps_offset_W_m += f.offset_W_m; }
  void operator()(const GpsDrift& f) const {
    out.gps_offset_W_m += f.rate_W_m_s * since_s;
    out.gps_velocity_offset_W_m_s += f.rate_W_m_s;
  }
  void operator()(const GpsDegraded& f) const {
    out.gps_satellites = out.gps_satellites ? std::min(*out.gps_satellites, f.satellites) : f.satellites;
    out.gps_accuracy_factor *= f.accuracy_factor;
  }
  void operator()(const RangefinderDropout&) const { out.range_lost = true; }
  void operator()(const RangefinderStuckMax&) const { out.range_stuck_max = true; }
  template <class Other>
  void operator()(const Other&) const {}  // not a sensor's
};

}  // namespace

SensorFaults sensor_faults(std::span<const Fault> all, std::span<const int> faults, std::span<const FaultState> states,
                           double t_s) {
  SensorFaults out;
  for (const int i : faults) {
    const FaultState& s = states[static_cast<std::size_t>(i)];
    if (s.active()) std::visit(SensorEffect{out, t_s - *s.began_s}, all[static_cast<std::size_t>(i)].kind);
  }
  return out;
}

std::optional<BatteryParams> faulted_battery(const BatteryParams& params, std::span<const Fault> all,
                                             std::span<const int> faults, std::span<const FaultState> states) {
  std::optional<BatteryParams> out;
  for (const int i : faults) {
    const auto* cells = std::get_if<BatteryCellFailure>(&all[static_cast<std::size_t>(i)].kind);
    if (!cells || !states[static_cast<std::size_t>(i)].active()) continue;
    if (!out) out = params;
    const double cutoff_pack_V = static_cast<double>(out->cells) * out->cutoff_cell_voltage_V;
    out->cells = std::max<std::int64_t>(1, out->cells - cells->cells_lost);
    out->cutoff_cell_voltage_V = cutoff_pack_V / static_cast<double>(out->cells);
    out->resistance_Ohm += cells->resistance_Ohm;
  }
  return out;
}

double charge_kept(std::span<const Fault> all, std::span<const int> faults, std::span<const FaultState> states,
                   double t_s) {
  double kept = 1.0;
  for (const int i : faults) {
    const auto* loss = std::get_if<BatteryCapacityLoss>(&all[static_cast<std::size_t>(i)].kind);
    if (loss && states[static_cast<std::size_t>(i)].began_s == t_s) kept *= 1.0 - loss->fraction;
  }
  return kept;
}

std::uint64_t active_fault_mask(std::span<const FaultState> states, std::span<const int> faults) {
  std::uint64_t mask = 0;
  for (const int i : faults) {
    if (states[static_cast<std::size_t>(i)].active()) mask |= std::uint64_t{1} << i;
  }
  return mask;
}

}  // namespace quadsim
