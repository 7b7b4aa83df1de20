#include "quadsim/models/airframe.hpp"

#include <cmath>
#include <sstream>

#include "quadsim/models/config_error.hpp"

namespace quadsim {

AirframeParams luukkonen2011() { return AirframeParams{}; }

namespace {

enum class Bound { Positive, NonNegative, Finite };

void require(double value, const char* field, Bound bound) {
  const bool ok = std::isfinite(value) && (bound == Bound::Finite || (bound == Bound::Positive ? value > 0.0 : value >= 0.0));
  if (ok) return;
  std::ostringstream why;
  if (!std::isfinite(value)) {
    why << "must be finite";
  } else {
    why << (bound == Bound::Positive ? "must be > 0" : "must be >= 0");
  }
  why << " (got " << value << ")";
  throw ConfigError(std::string("airframe.") + field, why.str());
}

}  // namespace

void validate(const AirframeParams& p) {
  require(p.mass_kg, "mass_kg", Bound::Positive);
  require(p.arm_length_m, "arm_length_m", Bound::Positive);
  require(p.thrust_coeff_N_s2, "thrust_coeff_N_s2", Bound::Positive);
  require(p.drag_torque_coeff_Nm_s2, "drag_torque_coeff_Nm_s2", Bound::NonNegative);
  require(p.rotor_inertia_kg_m2, "rotor_inertia_kg_m2", Bound::NonNegative);
  require(p.rotor_radius_m, "rotor_radius_m", Bound::Positive);
  require(p.rotor_height_m, "rotor_height_m", Bound::Finite);
  require(p.rotor_drag_coeff_kg, "rotor_drag_coeff_kg", Bound::NonNegative);
  const char* inertia_names[3] = {"inertia_kg_m2.xx", "inertia_kg_m2.yy", "inertia_kg_m2.zz"};
  const char* drag_names[3] = {"linear_drag_kg_s.x", "linear_drag_kg_s.y", "linear_drag_kg_s.z"};
  for (int i = 0; i < 3; ++i) {
    require(p.inertia_kg_m2[i], inertia_names[i], Bound::Positive);
    require(p.linear_drag_kg_s[i], drag_names[i], Bound::NonNegative);
  }
  // A rigid body's principal moments obey the triangle inequality (Ixx <= Iyy + Izz, ...).
  const Eigen::Vector3d& I = p.inertia_kg_m2;
  for (int i = 0; i < 3; ++i) {
    if (I[i] > I[(i + 1) % 3] + I[(i + 2) % 3]) {
      std::ostringstream why;
      why << "violates the triangle inequality of principal inertias (got " << I[i] << " > " << I[(i + 1) % 3] << " + "
          << I[(i + 2) % 3] << ")";
      throw ConfigError(std::string("airframe.") + inertia_names[i], why.str());
    }
  }
  require(p.motor.w_max_rad_s, "motor.w_max_rad_s", Bound::Positive);
  require(p.motor.time_constant_s, "motor.time_constant_s", Bound::NonNegative);
  require(p.motor.idle_throttle, "motor.idle_throttle", Bound::NonNegative);
  if (p.motor.idle_throttle >= 1.0) {
    std::ostringstream why;
    why << "must be < 1 (got " << p.motor.idle_throttle << ")";
    throw ConfigError("airframe.motor.idle_throttle", why.str());
  }
}

Eigen::Vector3d rotor_position_B_m(const AirframeParams& p, int rotor) {
  // Rotors 1..4 on +x, -y, -x, +y.
  static constexpr double kArm[4][2] = {{1.0, 0.0}, {0.0, -1.0}, {-1.0, 0.0}, {0.0, 1.0}};
  const auto i = static_cast<std::size_t>(rotor - 1);
  return {p.arm_length_m * kArm[i][0], p.arm_length_m * kArm[i][1], p.rotor_height_m};
}

double hover_rotor_speed_rad_s(const AirframeParams& p, double gravity_m_s2) {
  return std::sqrt(p.mass_kg * gravity_m_s2 / (4.0 * p.thrust_coeff_N_s2));
}

}  // namespace quadsim
