#include "quadsim/models/airframe.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "quadsim/models/propeller.hpp"

namespace quadsim {

void describe(Binder& b, MotorElectricParams& e) {
  b(e.kv_rad_s_V, {"kv_rad_s_V", "rad/s/V", kPositive, "Kv, the speed constant (rpm/V x pi/30); torque constant 1/Kv"});
  b(e.resistance_Ohm, {"resistance_Ohm", "Ohm", kNonNegative, "R, winding, ESC and leads"});
  b(e.no_load_current_A, {"no_load_current_A", "A", kNonNegative, "I_0, friction and iron losses"});
  b(e.supply_voltage_V, {"supply_voltage_V", "V", kPositive, "the supply without a battery"});
}

void describe(Binder& b, MotorParams& m) {
  b(m.w_max_rad_s, {"w_max_rad_s", "rad/s", kPositive, "rotor speed at full throttle; the commands' bound"});
  b(m.time_constant_s, {"time_constant_s", "s", kNonNegative, "first-order lag of a spin-up (0: ideal motor)"});
  b(m.time_constant_down_s, {"time_constant_down_s", "s", kNonNegative, "of a spin-down (absent: time_constant_s)"});
  b(m.idle_throttle, {"idle_throttle", "-", {0.0, 1.0, false, true}, "below this throttle the motor cuts off"});
  b(m.electric, {"electric", "", kAny, "back-EMF and resistance: the reachable speed follows the voltage (docs/propulsion.md)"});
}

void describe(Binder& b, AirframeParams& a) {
  b(a.mass_kg, {"mass_kg", "kg", kPositive, "m"});
  b(a.layout, {"layout", "-", kAny, "plus: rotor 1 on +x, then -y, -x, +y; x: turned 45 deg clockwise, rotor 1 front right"});
  b(a.arm_length_m, {"arm_length_m", "m", kPositive, "l, centre of mass to rotor axis"});
  b(a.thrust_coeff_N_s2, {"thrust_coeff_N_s2", "N s^2", kPositive, "k: T_i = k w_i^2"});
  b(a.thrust_linear_coeff_N_s, {"thrust_linear_coeff_N_s", "N s", kAny, "c1 of T_i = k w_i^2 + c1 w_i + c0"});
  b(a.thrust_offset_N, {"thrust_offset_N", "N", kAny, "c0 (T_i is held >= 0)"});
  b(a.drag_torque_coeff_Nm_s2, {"drag_torque_coeff_Nm_s2", "N m s^2", kNonNegative, "b: tau_i = (b / k) T_i, b w_i^2 for c1 = c0 = 0"});
  b(a.zero_thrust_advance_ratio, {"zero_thrust_advance_ratio", "-", kPositive,
                                  "J0: T = T_static (1 - J / J0), J = pi V / (w R), V the axial inflow (absent: none)"});
  b(a.rotor_inertia_kg_m2, {"rotor_inertia_kg_m2", "kg m^2", kNonNegative, "I_m, one rotor about its axis"});
  b(a.rotor_radius_m, {"rotor_radius_m", "m", kPositive, "R: the downwash, the ground effect"});
  b(a.rotor_height_m, {"rotor_height_m", "m", kAny, "the rotor discs' centres above the centre of mass, along z_B"});
  b(a.rotor_drag_coeff_kg_rad, {"rotor_drag_coeff_kg_rad", "kg/rad", kNonNegative,
                                "k_d of the rotor drag, N per (rad/s x m/s) (docs/model.md; 0: none)"});
  b(a.blade_flapping_rad_s_m, {"blade_flapping_rad_s_m", "rad s/m", kNonNegative,
                               "A_flap: each thrust tilts A_flap |v_perp| away from its in-plane air velocity (0: none)"});
  b(a.inertia_kg_m2, {"inertia_kg_m2", "kg m^2", kPositive, "diag(Ixx, Iyy, Izz); each <= the sum of the other two"});
  b(a.linear_drag_kg_s, {"linear_drag_kg_s", "kg/s", kNonNegative, "D_x, D_y, D_z, on the air-relative velocity"});
  b(a.motor, {"motor", "", kAny, "the motors (all four alike)"});
  b(a.battery, {"battery", "", kAny, "the pack the motors draw from (needs motor.electric; docs/propulsion.md)"});
}

AirframeParams luukkonen2011() { return AirframeParams{}; }

// Every number's source is in docs/airframes.md.
AirframeParams crazyflie2() {
  AirframeParams a;
  a.mass_kg = 0.027;
  a.layout = RotorLayout::x;
  a.arm_length_m = 0.043;
  a.thrust_coeff_N_s2 = 2.3e-8;
  a.drag_torque_coeff_Nm_s2 = 0.005964552 * 2.3e-8;  // Foerster's torque-to-thrust ratio [m] times k
  a.rotor_inertia_kg_m2 = 0.0;  // not published: no gyroscopic term
  a.rotor_radius_m = 0.0225;
  a.rotor_height_m = 0.035 * (0.043 / 0.225);  // the default mesh scaled to the arm
  a.rotor_drag_coeff_kg_rad = 10.2506e-7;
  a.inertia_kg_m2 = {1.657171e-5, 1.6655602e-5, 2.9261652e-5};
  a.linear_drag_kg_s = {0.0, 0.0, 0.0};
  a.motor.w_max_rad_s = 2500.0;
  a.motor.time_constant_s = 0.072;
  // The brushed motors on the 1S cell, calibrated to Bitcraze's thrust-stand row at 50 %
  // PWM (1.83 A at 3.71 V, 15924 rpm) with Foerster's b.
  a.motor.electric = MotorElectricParams{2084.0, 1.327, 0.0, 3.7};
  BatteryParams& cell = a.battery.emplace();
  cell.cells = 1;
  cell.capacity_mAh = 250.0;
  cell.resistance_Ohm = 0.2;           // the cell with the power path, from the same table
  cell.cutoff_cell_voltage_V = 3.0;    // the firmware's PM_BAT_CRITICAL_LOW_VOLTAGE
  cell.avionics_current_A = 0.24;      // the table's 0 % row
  return a;
}

AirframeParams x500() {
  AirframeParams a;
  a.mass_kg = 2.0;
  a.layout = RotorLayout::x;
  a.arm_length_m = 0.174 * std::numbers::sqrt2;  // rotors at (+-0.174, +-0.174) m
  a.thrust_coeff_N_s2 = 8.54858e-6;
  a.drag_torque_coeff_Nm_s2 = 0.016 * 8.54858e-6;  // momentConstant times motorConstant
  a.rotor_inertia_kg_m2 = 2.649858234714004e-5;
  a.rotor_radius_m = 0.2792307692307692 / 2.0;
  a.rotor_height_m = 0.06;
  a.rotor_drag_coeff_kg_rad = 8.06428e-5;
  a.inertia_kg_m2 = {0.02166666666666667, 0.02166666666666667, 0.04000000000000001};
  a.linear_drag_kg_s = {0.0, 0.0, 0.0};
  a.motor.w_max_rad_s = 1000.0;
  a.motor.time_constant_s = 0.0125;       // timeConstantUp
  a.motor.time_constant_down_s = 0.025;   // timeConstantDown
  return a;
}

AirframeParams racer_5inch() {
  AirframeParams a;
  a.mass_kg = 0.73;
  a.layout = RotorLayout::x;  // t_BM_: front right, rear right, rear left, front left, as quadsim's "x"
  a.arm_length_m = 0.17;
  a.thrust_coeff_N_s2 = 1.3298253500372892e-06;  // thrust_map_: T = c2 w^2 + c1 w + c0
  a.thrust_linear_coeff_N_s = 0.0038360810526746033;
  a.thrust_offset_N = -1.7689986848125325;
  a.drag_torque_coeff_Nm_s2 = 0.016 * 1.3298253500372892e-06;  // kappa_: torque = 0.016 m x thrust
  a.rotor_inertia_kg_m2 = 0.0;  // not in the model
  a.rotor_radius_m = 0.0635;    // 5-inch propellers, the class's
  a.rotor_height_m = 0.035 * (0.17 / 0.225);
  // J_ = m l^2 / 12 (4.5, 4.5, 7): Flightmare's box approximation.
  a.inertia_kg_m2 = 0.73 * 0.17 * 0.17 / 12.0 * Eigen::Vector3d(4.5, 4.5, 7.0);
  a.linear_drag_kg_s = {0.0, 0.0, 0.0};
  a.motor.w_max_rad_s = 2000.0;
  a.motor.time_constant_s = 0.05;            // 1 / motor_tau_inv_
  a.motor.idle_throttle = 150.0 / 2000.0;    // motor_omega_min_ of w_max
  return a;
}

namespace {

// Name i is made by kPresetMakers[i].
constexpr std::array<std::string_view, 4> kPresetNames{"luukkonen2011", "crazyflie2", "x500", "racer_5inch"};
constexpr std::array<AirframeParams (*)(), 4> kPresetMakers{luukkonen2011, crazyflie2, x500, racer_5inch};

}  // namespace

std::span<const std::string_view> airframe_preset_names() { return kPresetNames; }

AirframeParams airframe_preset(std::string_view name) {
  const auto it = std::find(kPresetNames.begin(), kPresetNames.end(), name);
  if (it == kPresetNames.end()) {
    std::string known;
    for (std::string_view n : kPresetNames) known += (known.empty() ? "" : ", ") + std::string(n);
    throw std::invalid_argument("no airframe preset named '" + std::string(name) + "' (" + known + ")");
  }
  return kPresetMakers[static_cast<std::size_t>(it - kPresetNames.begin())]();
}

void validate(const AirframeParams& p) {
  check_fields(p);
  if (!(static_thrust_N(p, p.motor.w_max_rad_s) > 0.0)) {
    std::ostringstream why;
    why << "leaves no thrust at motor.w_max_rad_s (k w^2 + c1 w + c0 = "
        << p.thrust_coeff_N_s2 * p.motor.w_max_rad_s * p.motor.w_max_rad_s +
               p.thrust_linear_coeff_N_s * p.motor.w_max_rad_s + p.thrust_offset_N
        << " N)";
    throw ConfigError(FieldPath() / "thrust_offset_N", why.str(),
                      {FieldPath() / "thrust_linear_coeff_N_s", FieldPath() / "motor" / "w_max_rad_s"});
  }
  if (p.battery) {
    if (!p.motor.electric) {
      throw ConfigError(FieldPath() / "battery", "needs motor.electric: the current drawn is the electric motors'",
                        {FieldPath() / "motor" / "electric"});
    }
    try {
      validate(*p.battery);
    } catch (const ConfigError& e) {
      throw e.prefixed(FieldPath() / "battery");
    }
  }
  // A rigid body's principal moments obey the triangle inequality (Ixx <= Iyy + Izz, ...).
  const Eigen::Vector3d& I = p.inertia_kg_m2;
  for (int i = 0; i < 3; ++i) {
    if (I[i] > I[(i + 1) % 3] + I[(i + 2) % 3]) {
      std::ostringstream why;
      why << "violates the triangle inequality of principal inertias (got " << I[i] << " > " << I[(i + 1) % 3] << " + "
          << I[(i + 2) % 3] << ")";
      throw ConfigError((FieldPath() / "inertia_kg_m2")[static_cast<std::size_t>(i)], why.str());
    }
  }
}

Eigen::Vector3d rotor_position_B_m(const AirframeParams& p, int rotor) {
  // Rotor i's arm at -90 (i - 1) deg from +x ("+": +x, -y, -x, +y), 45 deg further
  // clockwise in "x" (+x-y, -x-y, -x+y, +x+y, over sqrt 2).
  static constexpr double kPlus[4][2] = {{1.0, 0.0}, {0.0, -1.0}, {-1.0, 0.0}, {0.0, 1.0}};
  static constexpr double kX[4][2] = {{1.0, -1.0}, {-1.0, -1.0}, {-1.0, 1.0}, {1.0, 1.0}};
  const auto i = static_cast<std::size_t>(rotor - 1);
  if (p.layout == RotorLayout::x) {
    const double a = p.arm_length_m / std::numbers::sqrt2;
    return {a * kX[i][0], a * kX[i][1], p.rotor_height_m};
  }
  return {p.arm_length_m * kPlus[i][0], p.arm_length_m * kPlus[i][1], p.rotor_height_m};
}

int rotor_count(RotorLayout) { return 4; }  // "+" and "x" alike (models/mixer.hpp RotorVector)

double hover_rotor_speed_rad_s(const AirframeParams& p, double gravity_m_s2) {
  if (!quadratic_propeller(p)) return rotor_speed_for_thrust(p, p.mass_kg * gravity_m_s2 / 4.0);
  return std::sqrt(p.mass_kg * gravity_m_s2 / (4.0 * p.thrust_coeff_N_s2));
}

}  // namespace quadsim
