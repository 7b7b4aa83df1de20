#include "quadsim/models/motor.hpp"

#include <algorithm>
#include <cmath>

#include "quadsim/models/propeller.hpp"

namespace quadsim {

namespace {

double decay_over(double time_constant_s, double dt_s) {
  return time_constant_s > 0.0 ? std::exp(-dt_s / time_constant_s) : 0.0;
}

// The voltage that holds speed w steady: w / Kv + R (Kv Q_s(w) + I_0) [V].
double steady_voltage_V(const AirframeParams& a, const ThrustUnits& u, double w_rad_s) {
  const MotorElectricParams& e = *a.motor.electric;
  const double torque_Nm = a.drag_torque_coeff_Nm_s2 * units_at(u, w_rad_s);
  return w_rad_s / e.kv_rad_s_V + e.resistance_Ohm * (e.kv_rad_s_V * torque_Nm + e.no_load_current_A);
}

// The electric ESC: from a speed command in [0, w_max] to (throttle, target speed).
std::pair<double, double> electric_target(const AirframeParams& a, const ThrustUnits& units, double w_cmd_rad_s,
                                          double supply_V) {
  const double needed = supply_V > 0.0 ? steady_voltage_V(a, units, w_cmd_rad_s) / supply_V : kInf;
  const double u = w_cmd_rad_s > 0.0 ? std::min(needed, 1.0) : 0.0;
  if (u < a.motor.idle_throttle) return {0.0, 0.0};
  return {u, needed <= 1.0 ? w_cmd_rad_s : steady_speed_rad_s(a, supply_V)};
}

}  // namespace

MotorDecay motor_decay(const MotorParams& m, double dt) {
  return {decay_over(m.time_constant_s, dt), decay_over(m.time_constant_down_s.value_or(m.time_constant_s), dt)};
}

RotorVector throttle_to_target_speed(const MotorParams& m, const RotorVector& throttle) {
  RotorVector target;
  for (int i = 0; i < 4; ++i) {
    const double u = std::isfinite(throttle[i]) ? std::min(throttle[i], 1.0) : 0.0;
    target[i] = u < m.idle_throttle ? 0.0 : u * m.w_max_rad_s;
  }
  return target;
}

RotorVector motor_current_A(const AirframeParams& a, const RotorVector& w, const RotorVector& wdot) {
  const MotorElectricParams& e = *a.motor.electric;
  const RotorVector units = static_thrust_units(a, w);
  RotorVector current;
  for (int i = 0; i < 4; ++i) {
    // The shaft torque the motor supplies: the propeller's drag and the rotor's spin-up;
    // a rotor slowing faster than its drag alone would coasts (no regenerative braking).
    const double torque_Nm = std::max(a.drag_torque_coeff_Nm_s2 * units[i] + a.rotor_inertia_kg_m2 * wdot[i], 0.0);
    current[i] = w[i] > 0.0 ? e.kv_rad_s_V * torque_Nm + e.no_load_current_A : 0.0;
  }
  return current;
}

double steady_speed_rad_s(const AirframeParams& a, double voltage_V) {
  const MotorElectricParams& e = *a.motor.electric;
  const double drive_V = voltage_V - e.resistance_Ohm * e.no_load_current_A;
  if (!(drive_V > 0.0)) return 0.0;
  // Below the propeller's zero-thrust speed it has no load: w = Kv (V - R I_0).
  const ThrustUnits u = thrust_units(a);
  const double unloaded_rad_s = e.kv_rad_s_V * drive_V;
  if (units_at(u, unloaded_rad_s) == 0.0) return unloaded_rad_s;
  // With Q_s = b (w^2 + p w + q): A w^2 + B w + C = 0, A = R Kv b, B = 1/Kv + A p,
  // C = A q - (V - R I_0); its positive root in the form exact as A -> 0.
  const double A = e.resistance_Ohm * e.kv_rad_s_V * a.drag_torque_coeff_Nm_s2;
  const double B = 1.0 / e.kv_rad_s_V + A * u.p_rad_s, C = A * u.q_rad2_s2 - drive_V;
  return -2.0 * C / (B + std::sqrt(B * B - 4.0 * A * C));
}

double motor_power_W(const AirframeParams& a, const RotorVector& w, const RotorVector& wdot) {
  const MotorElectricParams& e = *a.motor.electric;
  const RotorVector current = motor_current_A(a, w, wdot);
  double power_W = 0.0;
  for (int i = 0; i < 4; ++i) power_W += (w[i] / e.kv_rad_s_V + e.resistance_Ohm * current[i]) * current[i];
  return power_W;
}

MotorStep step_motors(const AirframeParams& a, const RotorVector& w, const RotorVector& w_cmd, double dt,
                      const MotorDecay& decay, double supply_V) {
  const MotorParams& m = a.motor;
  MotorStep out;
  RotorVector target;
  if (m.electric) {
    const ThrustUnits u = thrust_units(a);
    for (int i = 0; i < 4; ++i) {
      const double cmd = std::isfinite(w_cmd[i]) ? std::clamp(w_cmd[i], 0.0, m.w_max_rad_s) : 0.0;
      std::tie(out.throttle[i], target[i]) = electric_target(a, u, cmd, supply_V);
    }
  } else {
    target = throttle_to_target_speed(m, w_cmd / m.w_max_rad_s);
    out.throttle = target / m.w_max_rad_s;
  }
  for (int i = 0; i < 4; ++i) {
    out.w_rad_s[i] = target[i] + (w[i] - target[i]) * (target[i] >= w[i] ? decay.up : decay.down);
  }
  out.wdot_rad_s2 = (out.w_rad_s - w) / dt;
  return out;
}

MotorStep step_motors(const AirframeParams& a, const RotorVector& w, const RotorVector& w_cmd, double dt) {
  const double supply_V = a.motor.electric ? a.motor.electric->supply_voltage_V : 0.0;
  return step_motors(a, w, w_cmd, dt, motor_decay(a.motor, dt), supply_V);
}

}  // namespace quadsim
