#pragma once
// The simulation loop, MuJoCo style: an immutable SimModel (built once from a SimConfig,
// meshes loaded) and a mutable SimData (state, sensors, log, and the physics backend),
// advanced by step(model, data, input). Bullet-free: the backend is behind a pointer.
//
// One tick (DESIGN.md): sensors sample; on a control tick the controller maps
// (reference, measurement) to U and the mixer to rotor commands (or the open-loop table
// gives the commands); the motors advance; the backend integrates the force model's
// wrench; contacts become events; divergence is checked; the tick is logged.

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "controllers/interface.hpp"
#include "engine/contact.hpp"
#include "engine/huge_page_allocator.hpp"
#include "engine/input.hpp"
#include "engine/mesh.hpp"
#include "engine/scene.hpp"
#include "engine/sensors.hpp"
#include "models/airframe.hpp"
#include "models/force_model.hpp"
#include "models/mixer.hpp"
#include "models/rigid_body.hpp"

namespace quadsim {

enum class Backend {
  bullet,      // Bullet rigid body: semi-implicit Euler, contacts
  analytical,  // RK4 of the Newton-Euler ODE; no ground, no obstacles, no contacts
};

struct DivergenceLimits {
  double max_position_m = 1e4;       // |p_W| beyond this is a runaway [m]
  double max_body_rate_rad_s = 1e3;  // |w_B| beyond this is a runaway [rad/s]
};

struct InitialCondition {
  RigidBodyState state;                       // at t = 0
  RotorVector w_rad_s = RotorVector::Zero();  // rotor speeds at t = 0 [rad/s]
};

struct SimConfig {
  AirframeParams airframe = luukkonen2011();
  WorldDesc world;
  VehicleDesc vehicle;
  Backend backend = Backend::bullet;
  double physics_rate_hz = 1000.0;  // fixed step 1/rate [Hz]
  double control_rate_hz = 500.0;   // closed loop only; must divide the physics rate [Hz]
  SensorsConfig sensors;            // every sensor rate must divide the physics rate
  MeasurementSource measurement = MeasurementSource::truth;
  std::uint64_t seed = 1;  // sensor noise
  int log_decimation = 1;  // log every n-th tick (and t = 0) [-]
  bool stop_on_first_contact = false;
  DivergenceLimits limits;
  InitialCondition initial;
};

// Immutable after make_model: the validated config and everything derived from it.
struct SimModel {
  SimConfig config;
  double dt_s = 0.0;                       // physics step [s]
  int control_period_ticks = 1;            // [ticks]
  SensorPeriods sensor_periods;            // sample periods [ticks], IMU noise factors
  MixerTables mixer;                       // the airframe's, for mix() every control tick
  double motor_decay = 0.0;                // the motors' lag over one step, exp(-dt / tau) [-]
  MeshAsset vehicle_mesh;                  // scaled by config.vehicle.mesh_scale
  std::vector<MeshAsset> obstacle_meshes;  // per obstacle; empty for primitive shapes

  // Name of a contact body id: 0 is the ground, i + 1 is obstacle i.
  const std::string& body_name(int id) const;
};

// Validates the config and loads the meshes (Bullet backend only). Throws
// std::invalid_argument naming the offending field, or MeshError naming the file.
SimModel make_model(const SimConfig& config);

struct LogRow {
  double t_s = 0.0;
  RigidBodyState state;
  EulerAngles eta = EulerAngles::Zero();          // ZYX from state.q_WB [rad]
  RotorVector w_rad_s = RotorVector::Zero();      // rotor speeds [rad/s]
  RotorVector w_cmd_rad_s = RotorVector::Zero();  // rotor speed commands [rad/s]
  ControlInput U = ControlInput::Zero();          // last controller output (zero open loop)
  Reference reference;                            // last set point (default open loop)
  bool in_contact = false;
};

// The telemetry log: one row per log_decimation ticks, for the whole run. Readers take a
// std::span<const LogRow>.
using TelemetryLog = std::vector<LogRow, HugePageAllocator<LogRow>>;

enum class StopReason { none, duration, stop_requested, contact, diverged };

struct RunStatus {
  StopReason reason = StopReason::none;
  double t_s = 0.0;    // when it stopped [s]
  std::string detail;  // e.g. "contact with pillar (rotor_1)", "non-finite state"
};

class PhysicsBackend;  // engine-internal

struct SimData {
  explicit SimData(const SimModel& model);
  SimData(SimData&&) noexcept;
  SimData& operator=(SimData&&) noexcept;
  ~SimData();

  std::int64_t tick = 0;
  double t_s = 0.0;  // tick * dt, never accumulated [s]
  RigidBodyState state;
  Eigen::Vector3d a_W_m_s2 = Eigen::Vector3d::Zero();  // (v(t) - v(t - dt)) / dt; zero at t = 0 [m/s^2]
  RotorVector w_rad_s = RotorVector::Zero();
  RotorVector w_cmd_rad_s = RotorVector::Zero();
  ControlInput U = ControlInput::Zero();
  Reference reference;
  SensorReadings sensors;
  FlightMeasurement measurement;
  SensorState sensor_state;
  std::vector<ContactEvent> contacts;           // this tick's events, every phase
  std::vector<ContactEvent> previous_contacts;  // last tick's (a buffer step() reuses, not for callers)
  std::vector<ContactEvent> contact_history;    // every begin and end event so far
  TelemetryLog log;
  RunStatus status;
  std::unique_ptr<PhysicsBackend> physics;
};

// One physics tick. Does nothing once data.status.reason is set.
void step(const SimModel& model, SimData& data, InputSource& input);

struct RunOptions {
  double duration_s = 1.0;                       // stop at this sim time [s]
  const std::atomic<bool>* stop_flag = nullptr;  // set (e.g. from SIGINT) to stop cleanly
};

// Steps until the duration, the stop flag, a divergence or (if configured) a contact.
// Returns data.status.
const RunStatus& run(const SimModel& model, SimData& data, InputSource& input, const RunOptions& options);

}  // namespace quadsim
