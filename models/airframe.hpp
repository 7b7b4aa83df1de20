#pragma once
// Immutable airframe parameters (the "model" in MuJoCo's model/data split).
// Validated once, then passed by const reference to every pure function.
// SI units on every field.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "quadsim/fields/fields.hpp"
#include "quadsim/models/battery.hpp"

namespace quadsim {

// A brushless motor and its ESC as a DC machine (docs/propulsion.md): the ESC applies
// throttle u of the supply voltage; the back-EMF w / Kv and the resistance R set the
// current, so the speed the motor can reach depends on the voltage. The torque constant
// is 1 / Kv [N m/A].
struct MotorElectricParams {
  double kv_rad_s_V = 100.0;       // Kv, the speed constant (a datasheet's rpm/V times pi/30) [rad/s/V]
  double resistance_Ohm = 0.1;     // R, the winding's with the ESC's and the leads' [Ohm]
  double no_load_current_A = 0.0;  // I_0, the friction and iron losses' current [A]
  double supply_voltage_V = 12.0;  // the supply without a battery: a bench supply's [V]
};

// First-order motor with saturation and low-throttle cut-off (paper, Section 3).
struct MotorParams {
  double w_max_rad_s = 1000.0;    // rotor speed at full throttle; the commands' bound [rad/s]
  double time_constant_s = 0.02;  // first-order lag of a spin-up; 0 means an ideal motor [s]
  std::optional<double> time_constant_down_s;  // of a spin-down; absent: time_constant_s [s]
  double idle_throttle = 0.05;    // below this throttle fraction the motor cuts off [-]
  std::optional<MotorElectricParams> electric;  // absent: the paper's linear throttle map
};

// Where the four rotors sit (docs/conventions.md): "+", rotor 1 on the +x arm, then -y,
// -x, +y; "x", the same rotors turned 45 deg clockwise seen from above, rotor 1 front
// right, then rear right, rear left, front left. Spins CCW, CW, CCW, CW in both.
enum class RotorLayout { plus, x };
template <>
struct EnumNames<RotorLayout> {
  static constexpr std::array<std::string_view, 2> names{"plus", "x"};
};

struct AirframeParams {
  double mass_kg = 0.468;                                       // m [kg]
  RotorLayout layout = RotorLayout::plus;                       // the rotors' places about the centre of mass
  double arm_length_m = 0.225;                                  // l, centre of mass to rotor axis [m]
  double thrust_coeff_N_s2 = 2.980e-6;                          // k: T_i = k w_i^2 [N s^2]
  double thrust_linear_coeff_N_s = 0.0;                         // c1 of T_i = k w^2 + c1 w + c0 (models/propeller.hpp) [N s]
  double thrust_offset_N = 0.0;                                 // c0 [N]
  double drag_torque_coeff_Nm_s2 = 1.140e-7;                    // b: tau_i = (b / k) T_i, b w_i^2 for c1 = c0 = 0 [N m s^2]
  std::optional<double> zero_thrust_advance_ratio;              // J0 of the inflow's T (1 - J / J0); absent: static [-]
  double rotor_inertia_kg_m2 = 3.357e-5;                        // I_m, one rotor about its axis [kg m^2]
  double rotor_radius_m = 0.12;                                 // R, the rotor discs of the default mesh [m]
  double rotor_height_m = 0.035;                                // the rotor discs' height above the centre of mass, along z_B [m]
  // k_d: rotor i's in-plane drag f_i = -k_d w_i v_perp,i (the blade flapping and induced
  // drag of RotorS and RotorPy); 0, the default, leaves it out [N / (rad/s m/s) = kg/rad]
  double rotor_drag_coeff_kg_rad = 0.0;
  // A_flap: the blade flapping's tilt of each rotor's thrust away from its in-plane air
  // velocity, A_flap |v_perp| (Mahony, Kumar & Corke 2012): a force -A_flap T_i v_perp,i at
  // the hub; 0, the default, leaves it out [rad/(m/s)]
  double blade_flapping_rad_s_m = 0.0;
  Eigen::Vector3d inertia_kg_m2{4.856e-3, 4.856e-3, 8.801e-3};  // diag(Ixx, Iyy, Izz) [kg m^2]
  Eigen::Vector3d linear_drag_kg_s{0.25, 0.25, 0.25};           // D_x, D_y, D_z, inertial frame [kg/s]
  MotorParams motor;
  std::optional<BatteryParams> battery;  // absent: the motors' supply is ideal (needs motor.electric)
};

// The fields, their units and ranges (fields/fields.hpp).
void describe(Binder& b, MotorElectricParams& e);
void describe(Binder& b, MotorParams& m);
void describe(Binder& b, AirframeParams& a);

// The default airframe: Luukkonen 2011, "Modelling and control of quadcopter".
AirframeParams luukkonen2011();
// Bitcraze's Crazyflie 2.x, 27 g, "x" (Foerster 2015's identification; RotorPy's rotor).
AirframeParams crazyflie2();
// Holybro's X500 class, 2 kg, "x" (PX4's Gazebo x500 model).
AirframeParams x500();
// A racing quadrotor, 0.73 kg, "x", thrust / weight 6.3 (Flightmare's default quadrotor,
// its polynomial thrust map).
AirframeParams racer_5inch();

// The airframe presets by name ("luukkonen2011" first, the default), and the one named
// so; std::invalid_argument naming the presets for another name.
std::span<const std::string_view> airframe_preset_names();
AirframeParams airframe_preset(std::string_view name);

// Throws ConfigError (fields/config_error.hpp) naming the first non-physical field,
// relative to the airframe, and its value, e.g. "mass_kg must be > 0 (got -1)".
void validate(const AirframeParams& params);

// Rotor i's hub (1..4) in the body frame: l along its arm of the layout
// (docs/conventions.md), at the rotor discs' height [m].
Eigen::Vector3d rotor_position_B_m(const AirframeParams& params, int rotor);
// How many rotors the layout has: what a rotor index (1..count) is checked against.
int rotor_count(RotorLayout layout);

// Rotor speed at which the four rotors together carry the weight: sqrt(m g / 4k) for the
// paper's propeller, the root of T_s(w) = m g / 4 for a polynomial [rad/s].
double hover_rotor_speed_rad_s(const AirframeParams& params, double gravity_m_s2);

}  // namespace quadsim
