#include "quadsim/models/airframe.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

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

namespace {

constexpr std::array<std::string_view, 1> kPresetNames{"luukkonen2011"};

}  // namespace

std::span<const std::string_view> airframe_preset_names() { return kPresetNames; }

AirframeParams airframe_preset(std::string_view) { return luukkonen2011(); }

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
