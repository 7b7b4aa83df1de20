#pragma once
// The simulation, MuJoCo style: an immutable SimModel (the validated config, the meshes
// and the static world's collision shapes, built once by make_model) and a mutable
// SimData (time, per-vehicle state, commands, sensor readings, contacts and the physics
// world), advanced by the tick. Bullet-free: the physics is behind a pointer.
//
// One tick (docs/engine.md):
//   sense(model, data)  the sensors sample the world at t;
//   -- the caller reads data.sensors (or measurement()) and writes each vehicle's
//      command into data: rotor speeds (data.w_cmd_rad_s, CommandKind::rotor_speeds) or
//      the control vector U (data.U, CommandKind::control_input, mixed every tick);
//   act(model, data)    motors, force model and integration from t to t + dt, contacts,
//                       divergence, then every attached observer that is due.
// step(model, data) is sense, then act on the commands already in data. input.hpp flies
// a vehicle from a controller or a rotor-speed table on top of this.
//
// Per-vehicle data are arrays indexed by the vehicle, v in [0, vehicle_count()), in the
// order of SimConfig::vehicles, as MuJoCo sizes its arrays by nbody.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "quadsim/controllers/interface.hpp"
#include "quadsim/engine/contact.hpp"
#include "quadsim/engine/estimator.hpp"
#include "quadsim/engine/faults.hpp"
#include "quadsim/engine/observer.hpp"
#include "quadsim/engine/random.hpp"
#include "quadsim/engine/sensors.hpp"
#include "quadsim/models/airframe.hpp"
#include "quadsim/models/downwash.hpp"
#include "quadsim/models/earth.hpp"
#include "quadsim/models/force_model.hpp"
#include "quadsim/models/ground_effect.hpp"
#include "quadsim/models/mixer.hpp"
#include "quadsim/models/motor.hpp"
#include "quadsim/models/rigid_body.hpp"
#include "quadsim/world/mesh.hpp"
#include "quadsim/world/scene.hpp"

namespace quadsim {

enum class Backend {
  bullet,      // Bullet rigid body: semi-implicit Euler, contacts
  analytical,  // RK4 of the Newton-Euler ODE; no ground, no obstacles, no contacts
};
template <>
struct EnumNames<Backend> {
  static constexpr std::array<std::string_view, 2> names{"bullet", "analytical"};
};

// The physics rate: a fixed step 1/rate [Hz].
inline constexpr Range kPhysicsRate_hz{0.0, 1e6, true};

struct DivergenceLimits {
  double max_position_m = 1e4;       // |p_W| beyond this is a runaway [m]
  double max_body_rate_rad_s = 1e3;  // |w_B| beyond this is a runaway [rad/s]
};
void describe(Binder& b, DivergenceLimits& l);

struct InitialCondition {
  RigidBodyState state;                       // at t = 0
  RotorVector rotor_speeds_rad_s = RotorVector::Zero();  // at t = 0 [rad/s]
};

// One vehicle: its airframe, its body (mesh, contact material), its sensors and its start.
struct VehicleConfig {
  std::string name = "vehicle";  // unique; names the vehicle in outputs and messages
  AirframeParams airframe = luukkonen2011();
  VehicleDesc vehicle;    // mesh, collision margin, material
  SensorsConfig sensors;  // every sensor rate must divide the physics rate
  MeasurementSource measurement = MeasurementSource::truth;
  InitialCondition initial;
};

struct SimConfig {
  WorldDesc world;                         // shared by every vehicle
  std::vector<VehicleConfig> vehicles{1};  // at least one; names unique, and not an obstacle's
  DownwashParams downwash;                 // each vehicle's wake on the others (models/downwash.hpp)
  WindParams wind;                         // the air's own motion (models/wind.hpp); make_model sets its ground_height_m
  SiteParams site;                         // where W is on Earth: its origin, air and magnetic field (models/earth.hpp)
  GroundEffectParams ground_effect;        // per rotor, above the ground and the obstacles (models/ground_effect.hpp)
  Backend backend = Backend::bullet;
  double physics_rate_hz = 1000.0;  // fixed step 1/rate, at most 1 MHz [Hz]
  double control_rate_hz = 500.0;   // input.hpp's closed loop; must divide the physics rate [Hz]
  std::uint64_t seed = 1;           // sensor noise and turbulence
  bool stop_on_first_contact = false;
  DivergenceLimits limits;
  std::vector<Fault> faults;        // at most kMaxFaults (engine/faults.hpp)
};

struct CollisionAssets;  // engine-internal: the static world's Bullet shapes

// What make_model derives for one vehicle, once.
struct VehicleConstants {
  std::shared_ptr<const MeshAsset> mesh;  // scaled by VehicleDesc::mesh_scale; the body frame
  double radius_m = 0.0;                  // bounding sphere of the mesh about the centre of mass [m]
  SensorPeriods sensor_periods;           // sample periods [ticks], IMU noise factors
  EstimatorConstants estimator;           // the EKF's noise model (used with measurement: estimate)
  MixerTables mixer;                      // the airframe's, for the mixer every tick
  MotorDecay motor_decay;                 // the motors' lag over one step, exp(-dt / tau) up and down [-]
  double battery_rc_decay = 0.0;          // the battery's RC pair over one step, exp(-dt / R1 C1) [-]
  std::vector<int> faults;                // its faults, indices into SimConfig::faults
};

// Immutable after make_model; shared by every SimData built from it (and by threads).
struct SimModel {
  SimConfig config;
  double dt_s = 0.0;                                              // physics step [s]
  int control_period_ticks = 1;                                   // [ticks]
  std::vector<VehicleConstants> vehicles;                         // per vehicle
  std::vector<std::shared_ptr<const MeshAsset>> obstacle_meshes;  // per obstacle; null for primitives
  std::shared_ptr<const CollisionAssets> collision;               // Bullet backend only

  int vehicle_count() const { return static_cast<int>(vehicles.size()); }
  // One id space for every body: 0 is the ground, 1..n the n obstacles, then the vehicles.
  int body_count() const { return 1 + static_cast<int>(config.world.obstacles.size()) + vehicle_count(); }
  int vehicle_body_id(int vehicle) const { return 1 + static_cast<int>(config.world.obstacles.size()) + vehicle; }
  // The vehicle index of body `id`; -1 for the ground and the obstacles.
  int vehicle_of_body(int id) const {
    const int v = id - vehicle_body_id(0);
    return v >= 0 ? v : -1;
  }
  const std::string& body_name(int id) const;
};

// Validates the config (ConfigError naming the field, fields/config_error.hpp), loads the
// meshes (MeshError naming the file; world/mesh.hpp keeps them for the next model) and,
// for the Bullet backend, builds the static world's collision shapes.
SimModel make_model(const SimConfig& config);

enum class CommandKind {
  rotor_speeds,   // data.w_cmd_rad_s: the speed each motor heads for over the coming tick [rad/s]
  control_input,  // data.U, mixed into data.w_cmd_rad_s every tick
};

// controller_lost: a controller in another process (SITL) stopped answering (ControllerLost).
enum class StopReason { none, duration, stop_requested, contact, diverged, controller_lost, battery_depleted };
template <>
struct EnumNames<StopReason> {
  static constexpr std::array<std::string_view, 7> names{"none",     "duration", "stop_requested",  "contact",
                                                         "diverged", "controller_lost", "battery_depleted"};
};

// The flight itself ended: a divergence, a contact stop, a spent battery. act() does
// nothing until reset (nor after controller_lost).
constexpr bool flight_ended(StopReason r) {
  return r == StopReason::diverged || r == StopReason::contact || r == StopReason::battery_depleted;
}
// The run reached an end its expectations judge: its duration, a contact stop, a spent battery.
constexpr bool judged_end(StopReason r) {
  return r == StopReason::duration || r == StopReason::contact || r == StopReason::battery_depleted;
}

// A vehicle's electric drive (motor.electric) and battery (airframe.battery) now.
struct PowerState {
  BatteryState battery;                          // with a battery
  double supply_V = 0.0;                         // what the ESCs see: the loaded battery's, or the bench supply's [V]
  double current_A = 0.0;                        // the battery's over the last tick [A]
  RotorVector throttle = RotorVector::Zero();    // the ESCs' over the last tick [-]
};

struct RunStatus {
  StopReason reason = StopReason::none;
  double t_s = 0.0;    // when it stopped [s]
  std::string detail;  // e.g. "contact with pillar (rotor_1)", "non-finite state"
};

class PhysicsBackend;  // engine-internal

// A vehicle's Dryden filters and their noise stream (splitmix64(seed, 2^40 + vehicle),
// apart from the sensors' streams 3 vehicle + 0..2).
struct TurbulenceState {
  TurbulenceState(std::uint64_t seed, int vehicle);
  NormalRng rng;
  DrydenState filters;
};

struct SimData {
  // At t = 0 in the model's initial condition (see reset).
  explicit SimData(const SimModel& model);
  SimData(SimData&&) noexcept;
  SimData& operator=(SimData&&) noexcept;
  ~SimData();

  std::int64_t tick = 0;
  double t_s = 0.0;  // tick * dt, never accumulated [s]
  RunStatus status;  // diverged or a contact stop: act() does nothing until reset

  // Per vehicle: the state and what the motors and sensors made of it.
  std::vector<RigidBodyState> state;
  std::vector<Eigen::Vector3d> a_W_m_s2;  // (v(t) - v(t - dt)) / dt; zero at t = 0 [m/s^2]
  std::vector<RotorVector> w_rad_s;       // rotor speeds now [rad/s]
  std::vector<RotorState> rotors;         // over the last tick: speeds at its start, and their slope
  // The air over the last tick: the part held over it (turbulence, the others' wakes, the
  // ground effect) and the wind field from its start; and the air's velocity at the
  // vehicle at its start, all parts together [m/s].
  std::vector<AirOverStep> air;
  std::vector<Eigen::Vector3d> wind_W_m_s;
  std::vector<WakeSource> wakes;            // the vehicle's wake over the last tick (SimConfig::downwash)
  std::vector<TurbulenceState> turbulence;  // with SimConfig::wind.turbulence
  std::vector<SensorReadings> sensors;
  std::vector<SensorState> sensor_state;
  std::vector<VehicleEstimate> estimate;  // run for a vehicle whose measurement is `estimate`
  std::vector<PowerState> power;          // the electric drive and battery (zero for the paper's motor)
  std::vector<FaultOdometer> odometer;    // the path flown, for the faults' conditions
  std::vector<FaultState> faults;         // per fault of SimConfig::faults: when it began and ended
  std::vector<std::uint64_t> faults_active;  // per vehicle: bit i set while its fault i is active

  // Per vehicle: the commands, written by the caller between sense() and act().
  std::vector<CommandKind> command;
  std::vector<RotorVector> w_cmd_rad_s;  // with control_input, act() writes the mixer's output here
  std::vector<ControlInput> U;           // [N, N m, N m, N m]
  std::vector<Reference> reference;      // the set point being tracked; logged, not used by act()
  std::vector<AttitudeCommand> commanded;  // what the controller asked its inner loops for; logged

  std::vector<ContactEvent> contacts;           // the last tick's events, every phase
  std::vector<ContactEvent> previous_contacts;  // the tick before's (a buffer act() reuses)
  ObserverList observers;

  std::unique_ptr<PhysicsBackend> physics;
};

struct ResetOptions {
  std::optional<std::uint64_t> seed = {};      // sensor noise and turbulence; default: the model's
  std::vector<InitialCondition> initial = {};  // one per vehicle; empty: the model's
};

// Back to t = 0: state, rotor speeds, commands (rotor speeds at the initial speeds),
// sensors reseeded, contacts and status cleared, and every attached observer observes
// the new start. Keeps the physics world and its static shapes: nothing is rebuilt.
// Throws ConfigError for a non-finite initial condition or a wrong count.
void reset(const SimModel& model, SimData& data, const ResetOptions& options = {});

// Moves one vehicle to `state` now, keeping the time; its contacts are forgotten.
void set_state(const SimModel& model, SimData& data, int vehicle, const RigidBodyState& state);

// Step 1: every sensor due at this tick samples the world.
void sense(const SimModel& model, SimData& data);

// What vehicle v's controller sees now, from its readings (MeasurementSource).
FlightMeasurement measurement(const SimModel& model, const SimData& data, int vehicle);

// Step 2: applies the commands and advances one tick. Does nothing after a divergence or
// a contact stop (data.status), until reset.
void act(const SimModel& model, SimData& data);

// sense, then act.
void step(const SimModel& model, SimData& data);

// Whether any vehicle can fly in moving air: a wind, or another vehicle's wake.
bool has_wind(const SimModel& model);

// The number of ticks in `duration_s` of sim time.
std::int64_t ticks_in(const SimModel& model, double duration_s);

}  // namespace quadsim
