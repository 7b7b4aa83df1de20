#include "quadsim/models/airframe.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace quadsim {

void describe(Binder& b, MotorParams& m) {
  b(m.w_max_rad_s, {"w_max_rad_s", "rad/s", kPositive, "rotor speed at full throttle"});
  b(m.time_constant_s, {"time_constant_s", "s", kNonNegative, "first-order lag (0: ideal motor)"});
  b(m.idle_throttle, {"idle_throttle", "-", {0.0, 1.0, false, true}, "below this throttle the motor cuts off"});
}

void describe(Binder& b, AirframeParams& a) {
  b(a.mass_kg, {"mass_kg", "kg", kPositive, "m"});
  b(a.layout, {"layout", "-", kAny, "plus: rotor 1 on +x, then -y, -x, +y; x: turned 45 deg clockwise, rotor 1 front right"});
  b(a.arm_length_m, {"arm_length_m", "m", kPositive, "l, centre of mass to rotor axis"});
  b(a.thrust_coeff_N_s2, {"thrust_coeff_N_s2", "N s^2", kPositive, "k: T_i = k w_i^2"});
  b(a.drag_torque_coeff_Nm_s2, {"drag_torque_coeff_Nm_s2", "N m s^2", kNonNegative, "b: tau_i = b w_i^2"});
  b(a.rotor_inertia_kg_m2, {"rotor_inertia_kg_m2", "kg m^2", kNonNegative, "I_m, one rotor about its axis"});
  b(a.rotor_radius_m, {"rotor_radius_m", "m", kPositive, "R: the downwash, the ground effect"});
  b(a.rotor_height_m, {"rotor_height_m", "m", kAny, "the rotor discs' centres above the centre of mass, along z_B"});
  b(a.rotor_drag_coeff_kg_rad, {"rotor_drag_coeff_kg_rad", "kg/rad", kNonNegative,
                                "k_d of the rotor drag, N per (rad/s x m/s) (docs/model.md; 0: none)"});
  b(a.inertia_kg_m2, {"inertia_kg_m2", "kg m^2", kPositive, "diag(Ixx, Iyy, Izz); each <= the sum of the other two"});
  b(a.linear_drag_kg_s, {"linear_drag_kg_s", "kg/s", kNonNegative, "D_x, D_y, D_z, on the air-relative velocity"});
  b(a.motor, {"motor", "", kAny, "the motors (all four alike)"});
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
  a.motor.time_constant_s = 0.0125;  // timeConstantUp; its 0.025 s down is not modelled
  return a;
}

namespace {

// Name i is made by kPresetMakers[i].
constexpr std::array<std::string_view, 3> kPresetNames{"luukkonen2011", "crazyflie2", "x500"};
constexpr std::array<AirframeParams (*)(), 3> kPresetMakers{luukkonen2011, crazyflie2, x500};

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

double hover_rotor_speed_rad_s(const AirframeParams& p, double gravity_m_s2) {
  return std::sqrt(p.mass_kg * gravity_m_s2 / (4.0 * p.thrust_coeff_N_s2));
}

}  // namespace quadsim
