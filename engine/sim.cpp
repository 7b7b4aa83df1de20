#include "quadsim/engine/sim.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "quadsim/engine/detail/physics.hpp"
#include "quadsim/fields/config_error.hpp"
#include "quadsim/models/motor.hpp"
#include "quadsim/models/propeller.hpp"
#include "quadsim/world/geometry.hpp"

namespace quadsim {

namespace {

// Beyond 2^53 ticks, tick * dt no longer tells consecutive ticks apart.
constexpr double kMaxTicks = 9007199254740992.0;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// A problem of a part named below where the part sits.
template <class Check>
void checked(const FieldPath& at, Check&& check) {
  try {
    check();
  } catch (const ConfigError& e) {
    throw e.prefixed(at);
  }
}

// A rate as a whole number of physics ticks.
int period_ticks(double physics_rate_hz, double rate_hz, const FieldPath& field) {
  check_number(rate_hz, kPositive, field);
  const double ratio = physics_rate_hz / rate_hz;
  const double ticks = std::round(ratio);
  if (ticks < 1.0 || std::abs(ratio - ticks) > 1e-9 * ratio) {
    throw ConfigError(
        field, "must divide the physics rate " + number(physics_rate_hz) + " Hz (got " + number(rate_hz) + " Hz)");
  }
  if (ticks > std::numeric_limits<int>::max()) {
    throw ConfigError(field, "is too slow: more than 2^31 physics ticks per sample (got " + number(rate_hz) + " Hz)");
  }
  return static_cast<int>(ticks);
}

void validate_obstacle(const Obstacle& o) {
  if (o.name.empty() || o.name == kGroundName) throw ConfigError(FieldPath() / "name", "must be non-empty and not \"ground\"");
  if (!o.p_W_m.allFinite() || !o.q_WO.coeffs().allFinite() || o.q_WO.norm() == 0.0) {
    throw ConfigError(FieldPath(), "pose must be finite, with a non-zero quaternion");
  }
  std::visit([](const auto& shape) { check_fields(shape); }, o.shape);
  checked(FieldPath() / "material", [&] { check_fields(o.material); });
}

void validate_world(const WorldDesc& w) {
  if (!w.g_W_m_s2.allFinite()) throw ConfigError(FieldPath() / "g_W_m_s2", "must be finite");
  checked(FieldPath() / "ground", [&] { check_fields(w.ground); });
  std::set<std::string> names;
  for (std::size_t i = 0; i < w.obstacles.size(); ++i) {
    const FieldPath at = (FieldPath() / "obstacles")[i];
    checked(at, [&] { validate_obstacle(w.obstacles[i]); });
    if (!names.insert(w.obstacles[i].name).second) {
      throw ConfigError(at / "name", "\"" + w.obstacles[i].name + "\" is not unique");
    }
  }
}

void validate_initial(const InitialCondition& ic) {
  const RigidBodyState& s = ic.state;
  if (!s.p_W.allFinite() || !s.v_W.allFinite() || !s.w_B.allFinite() || !s.q_WB.coeffs().allFinite() ||
      s.q_WB.norm() == 0.0) {
    throw ConfigError(FieldPath() / "initial" / "state", "must be finite, with a non-zero quaternion");
  }
  if (!ic.rotor_speeds_rad_s.allFinite() || (ic.rotor_speeds_rad_s.array() < 0.0).any()) {
    throw ConfigError(FieldPath() / "initial" / "rotor_speeds_rad_s", "must be finite, >= 0");
  }
}

// The fields of one vehicle, named as in a one-vehicle scenario file.
void validate_vehicle(const VehicleConfig& v) {
  if (v.name.empty()) throw ConfigError(FieldPath() / "name", "must not be empty");
  checked(FieldPath() / "airframe", [&] { validate(v.airframe); });
  validate_initial(v.initial);
  checked(FieldPath() / "vehicle", [&] { check_fields(v.vehicle); });
  checked(FieldPath() / "sensors", [&] { check_fields(v.sensors); });
}

// Each fault breaks a vehicle there is, in a part it has.
void validate_faults(const SimConfig& c) {
  if (c.faults.size() > kMaxFaults) {
    throw ConfigError(FieldPath() / "faults", "lists " + std::to_string(c.faults.size()) + " faults; at most " +
                                                  std::to_string(kMaxFaults));
  }
  for (std::size_t i = 0; i < c.faults.size(); ++i) {
    const Fault& f = c.faults[i];
    const FieldPath at = (FieldPath() / "faults")[i];
    if (f.vehicle < 0 || static_cast<std::size_t>(f.vehicle) >= c.vehicles.size()) {
      throw ConfigError(at / "vehicle", "must be a vehicle index in [0, " + std::to_string(c.vehicles.size()) +
                                            ") (got " + std::to_string(f.vehicle) + ")");
    }
    checked(at, [&] { validate(f, c.vehicles[static_cast<std::size_t>(f.vehicle)].airframe); });
  }
}

void validate_config(const SimConfig& c) {
  check_number(c.physics_rate_hz, kPhysicsRate_hz, FieldPath() / "physics_rate_hz");
  checked(FieldPath() / "world", [&] { validate_world(c.world); });
  checked(FieldPath() / "limits", [&] { check_fields(c.limits); });
  if (c.vehicles.empty()) throw ConfigError(FieldPath() / "vehicles", "must list at least one vehicle");
  std::set<std::string> names;
  for (std::size_t v = 0; v < c.vehicles.size(); ++v) {
    const FieldPath at = (FieldPath() / "vehicles")[v];
    checked(at, [&] { validate_vehicle(c.vehicles[v]); });
    if (!names.insert(c.vehicles[v].name).second) {
      throw ConfigError(at / "name", "\"" + c.vehicles[v].name + "\" is not unique");
    }
  }
  // One name space for every body (SimModel::body_name). A lone vehicle's name names
  // nothing in a contact or an output, so only several vehicles need it.
  for (std::size_t v = 0; v < c.vehicles.size() && c.vehicles.size() > 1; ++v) {
    const std::string& name = c.vehicles[v].name;
    const bool obstacle = std::any_of(c.world.obstacles.begin(), c.world.obstacles.end(),
                                      [&](const Obstacle& o) { return o.name == name; });
    if (obstacle || name == kGroundName) {
      throw ConfigError((FieldPath() / "vehicles")[v] / "name",
                        "\"" + name + "\" already names " + (obstacle ? "an obstacle" : "the ground"));
    }
  }
  validate_faults(c);
  checked(FieldPath() / "world" / "downwash", [&] { validate(c.downwash); });
  checked(FieldPath() / "world" / "wind", [&] { validate(c.wind); });
  checked(FieldPath() / "world" / "ground_effect", [&] { validate(c.ground_effect); });
}

// The backend's view of the model: the world and each vehicle as a body.
PhysicsSetup physics_setup(const SimModel& m) {
  PhysicsSetup setup;
  setup.g_W_m_s2 = m.config.world.g_W_m_s2;
  setup.ground = m.config.world.ground;
  setup.obstacles = m.config.world.obstacles;
  setup.obstacle_meshes = m.obstacle_meshes;
  for (std::size_t v = 0; v < m.vehicles.size(); ++v) {
    const VehicleConfig& vc = m.config.vehicles[v];
    setup.vehicles.push_back({.airframe = &vc.airframe,
                              .material = vc.vehicle.material,
                              .initial = vc.initial.state,
                              .mesh = m.vehicles[v].mesh,
                              .collision_margin_m = vc.vehicle.collision_margin_m});
  }
  setup.collision = m.collision;
  return setup;
}

// Vehicles that start inside each other are not a start.
void require_vehicles_apart(const SimModel& m) {
  const auto overlap = first_overlapping_vehicles(physics_setup(m));
  if (!overlap) return;
  const FieldPath a = (FieldPath() / "vehicles")[static_cast<std::size_t>(overlap->first)];
  const FieldPath b = (FieldPath() / "vehicles")[static_cast<std::size_t>(overlap->second)];
  throw ConfigError(b / "initial" / "p_W_m",
                    "starts inside vehicle \"" + m.config.vehicles[static_cast<std::size_t>(overlap->first)].name +
                        "\" (their collision shapes overlap)",
                    {a / "initial" / "p_W_m"});
}

// Each dropout ends after it starts.
void validate_dropouts(const GpsConfig& gps, const FieldPath& at) {
  for (std::size_t i = 0; i < gps.dropouts.size(); ++i) {
    const Outage& o = gps.dropouts[i];
    if (!(o.end_s > o.start_s)) {
      throw ConfigError((at / "dropouts")[i] / "end_s",
                        "must be > start_s " + number(o.start_s) + " (got " + number(o.end_s) + ")");
    }
  }
}

// The soft iron S maps the field into what the chip reads: it must keep every direction
// (flight software calibrates with S^-1).
void validate_soft_iron(const MagnetometerConfig& mag, const FieldPath& at) {
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> S(mag.soft_iron.data());
  const double det = S.determinant();
  if (!(std::abs(det) >= 1e-6)) {
    throw ConfigError(at / "soft_iron", "must be invertible (determinant " + number(det) + ")");
  }
}

// The EKF's covariance step: a whole number of IMU samples.
int filter_period_ticks(const SimConfig& c, const SensorsConfig& s, int imu_period_ticks, const FieldPath& at) {
  const int ticks = period_ticks(c.physics_rate_hz, s.estimator.filter_rate_hz, at / "filter_rate_hz");
  if (ticks % imu_period_ticks != 0) {
    throw ConfigError(at / "filter_rate_hz", "must divide the IMU rate " + number(s.imu.rate_hz) + " Hz (got " +
                                                 number(s.estimator.filter_rate_hz) + " Hz)");
  }
  return ticks;
}

SensorPeriods sensor_periods(const SimConfig& c, const SensorsConfig& s, double dt_s, const FieldPath& vehicle) {
  const double f = c.physics_rate_hz;
  const FieldPath at = vehicle / "sensors";
  SensorPeriods p;
  p.truth = period_ticks(f, s.truth.rate_hz, at / "truth" / "rate_hz");
  p.imu = period_ticks(f, s.imu.rate_hz, at / "imu" / "rate_hz");
  p.pose = period_ticks(f, s.pose.rate_hz, at / "pose" / "rate_hz");
  p.rangefinder = period_ticks(f, s.rangefinder.rate_hz, at / "rangefinder" / "rate_hz");
  p.barometer = period_ticks(f, s.barometer.rate_hz, at / "barometer" / "rate_hz");
  p.magnetometer = period_ticks(f, s.magnetometer.rate_hz, at / "magnetometer" / "rate_hz");
  p.gps = period_ticks(f, s.gps.rate_hz, at / "gps" / "rate_hz");
  validate_dropouts(s.gps, at / "gps");
  validate_soft_iron(s.magnetometer, at / "magnetometer");
  // A fix is delivered on the first tick at or after its latency.
  p.gps_latency = static_cast<std::int64_t>(std::ceil(s.gps.latency_s / dt_s - 1e-9));
  const double imu_period_s = p.imu * dt_s;
  p.imu_white_per_density_rthz = 1.0 / std::sqrt(imu_period_s);
  p.imu_walk_per_density_rts = std::sqrt(imu_period_s);
  p.imu_filter_alpha = low_pass_alpha(s.imu.filter_cutoff_hz, imu_period_s);
  p.baro_drift = gauss_markov(s.barometer.drift_Pa, s.barometer.drift_time_s, p.barometer * dt_s);
  const double fix_period_s = p.gps * dt_s;
  p.gps_horizontal_drift = gauss_markov(s.gps.horizontal_drift_m, s.gps.drift_time_s, fix_period_s);
  p.gps_vertical_drift = gauss_markov(s.gps.vertical_drift_m, s.gps.drift_time_s, fix_period_s);
  return p;
}

std::shared_ptr<const MeshAsset> load_scaled(const std::filesystem::path& file, double scale) {
  return load_mesh_shared(file, static_cast<float>(scale));
}

// The ground is finite: the divergence limit must stop a run before any part of a
// vehicle can leave the ground square, or it would fall through where the ground ends.
void validate_ground_extent(const SimModel& m) {
  const SimConfig& c = m.config;
  double radius_m = 0.0;
  for (std::size_t v = 0; v < m.vehicles.size(); ++v) {
    radius_m = std::max(radius_m, m.vehicles[v].radius_m + c.vehicles[v].vehicle.collision_margin_m);
  }
  const double needed_m = c.limits.max_position_m + radius_m;
  if (c.world.ground.half_size_m < needed_m) {
    throw ConfigError(FieldPath() / "world" / "ground" / "half_size_m",
                      "must be >= limits.max_position_m + the vehicle's radius = " + number(needed_m) + " m (got " +
                          number(c.world.ground.half_size_m) + " m): the vehicle could leave the ground",
                      {FieldPath() / "limits" / "max_position_m"});
  }
}

VehicleConstants vehicle_constants(const SimConfig& c, std::size_t v, double dt_s) {
  const VehicleConfig& vc = c.vehicles[v];
  VehicleConstants k;
  k.mesh = load_scaled(vc.vehicle.mesh_file, vc.vehicle.mesh_scale);
  k.radius_m = bounding_radius_m(*k.mesh);
  k.sensor_periods = sensor_periods(c, vc.sensors, dt_s, (FieldPath() / "vehicles")[v]);
  if (vc.measurement == MeasurementSource::estimate) {  // its keys are checked only when it runs
    k.estimator = estimator_constants(vc.sensors, c.site, c.world.ground.height_m, dt_s, k.sensor_periods.imu,
                                      filter_period_ticks(c, vc.sensors, k.sensor_periods.imu,
                                                          (FieldPath() / "vehicles")[v] / "sensors" / "estimator"));
  }
  k.mixer = mixer_tables(vc.airframe);
  k.motor_decay = motor_decay(vc.airframe.motor, dt_s);
  if (vc.airframe.battery) k.battery_rc_decay = rc_decay(*vc.airframe.battery, dt_s);
  for (std::size_t i = 0; i < c.faults.size(); ++i) {
    if (c.faults[i].vehicle == static_cast<int>(v)) k.faults.push_back(static_cast<int>(i));
  }
  return k;
}

std::unique_ptr<PhysicsBackend> make_backend(const SimModel& m) {
  const PhysicsSetup setup = physics_setup(m);
  return m.config.backend == Backend::bullet ? make_bullet_backend(setup) : make_analytical_backend(setup);
}

const std::string& part_name(const SimModel& m, int vehicle, int part) {
  static const std::string none;
  const std::vector<MeshPart>& parts = m.vehicles[static_cast<std::size_t>(vehicle)].mesh->parts;
  return part >= 0 && static_cast<std::size_t>(part) < parts.size() ? parts[static_cast<std::size_t>(part)].name : none;
}

// "" with one vehicle, else "NAME: ", before what a message says of one vehicle.
std::string about(const SimModel& m, int vehicle) {
  return m.vehicle_count() == 1 ? "" : m.config.vehicles[static_cast<std::size_t>(vehicle)].name + ": ";
}

// "wall (rotor_1)", or with another vehicle "b (rotor_1 on its rotor_3)".
std::string describe_contact(const ContactEvent& e) {
  return e.other + " (" + e.part + (e.other_part.empty() ? "" : " on its " + e.other_part) + ")";
}

// Element n of events, appended if need be, and n advanced. Assigning to a kept element
// reuses its strings' buffers.
ContactEvent& next_event(std::vector<ContactEvent>& events, std::size_t& n) {
  if (n == events.size()) events.emplace_back();
  return events[n++];
}

bool same_pair(const ContactEvent& e, int vehicle, int other_id) {
  return e.vehicle == vehicle && e.other_id == other_id;
}

bool touched_before(const std::vector<ContactEvent>& previous, int vehicle, int other_id) {
  return std::any_of(previous.begin(), previous.end(), [&](const ContactEvent& e) {
    return e.phase != ContactPhase::end && same_pair(e, vehicle, other_id);
  });
}

// Pairs touching now begin or persist; pairs that touched last tick and no longer do end.
// This tick's and last tick's events swap buffers and are overwritten in place, so that
// a steady contact allocates nothing. Returns whether a contact began or ended.
bool update_contacts(const SimModel& m, SimData& d, std::vector<ContactEvent>& previous) {
  std::swap(d.contacts, previous);
  std::vector<ContactEvent>& events = d.contacts;
  std::size_t n = 0;
  for (const ContactSample& s : d.physics->touching()) {
    ContactEvent& e = next_event(events, n);
    e.t_s = d.t_s;
    e.vehicle = s.vehicle;
    e.other_id = s.other_id;
    e.other = m.body_name(s.other_id);
    e.other_vehicle = m.vehicle_of_body(s.other_id);
    e.phase = touched_before(previous, s.vehicle, s.other_id) ? ContactPhase::persist : ContactPhase::begin;
    e.part = part_name(m, s.vehicle, s.part);
    e.other_part = e.other_vehicle >= 0 ? part_name(m, e.other_vehicle, s.other_part) : std::string();
    e.p_W_m = s.p_W_m;
    e.n_W = s.n_W;
    e.normal_impulse_N_s = s.normal_impulse_N_s;
    e.relative_speed_m_s = s.relative_speed_m_s;
  }
  const std::size_t touching = n;
  for (const ContactEvent& e : previous) {
    if (e.phase == ContactPhase::end) continue;
    const auto first = events.begin(), last = events.begin() + static_cast<std::ptrdiff_t>(touching);
    if (std::any_of(first, last, [&](const ContactEvent& now) { return same_pair(now, e.vehicle, e.other_id); })) {
      continue;
    }
    ContactEvent& ended = next_event(events, n);
    ended = e;
    ended.phase = ContactPhase::end;
    ended.t_s = d.t_s;
  }
  events.resize(n);
  bool changed = false;
  for (const ContactEvent& e : events) {
    if (e.phase == ContactPhase::persist) continue;
    changed = true;
    if (e.phase == ContactPhase::begin && m.config.stop_on_first_contact && d.status.reason == StopReason::none) {
      d.status = {StopReason::contact, d.t_s, about(m, e.vehicle) + "contact with " + describe_contact(e)};
    }
  }
  return changed;
}

bool finite(const RigidBodyState& s) {
  return s.p_W.allFinite() && s.v_W.allFinite() && s.q_WB.coeffs().allFinite() && s.w_B.allFinite();
}

bool within_limits(const RigidBodyState& s, const DivergenceLimits& limits) {
  return finite(s) && s.p_W.norm() <= limits.max_position_m && s.w_B.norm() <= limits.max_body_rate_rad_s;
}

void check_divergence(const SimModel& m, SimData& d, int vehicle) {
  // Tested first so that a normal tick builds no message (a string stream costs more
  // than all the rest of the engine's own per-tick work).
  const DivergenceLimits& limits = m.config.limits;
  const RigidBodyState& s = d.state[static_cast<std::size_t>(vehicle)];
  if (within_limits(s, limits) || d.status.reason != StopReason::none) return;
  std::ostringstream why;
  why << about(m, vehicle);
  if (!finite(s)) {
    why << "non-finite state";
  } else if (s.p_W.norm() > limits.max_position_m) {
    why << "|p_W| = " << s.p_W.norm() << " m exceeds " << limits.max_position_m << " m";
  } else {
    why << "|w_B| = " << s.w_B.norm() << " rad/s exceeds " << limits.max_body_rate_rad_s << " rad/s";
  }
  d.status = {StopReason::diverged, d.t_s, why.str()};
}

// Each vehicle's wake from its state and rotor speeds at the tick's start, and the sum
// of the others' wakes at each vehicle's centre of mass, added to its held wind: O(n^2)
// pairs of which most end at one dot product (beside or above the source, or beyond its
// range).
void blow_wakes(const SimModel& m, SimData& d) {
  const std::size_t n = m.vehicles.size();
  for (std::size_t v = 0; v < n; ++v) {
    const AirframeParams& a = m.config.vehicles[v].airframe;
    const RotorVector& w = d.rotors[v].w_rad_s;
    const double thrust_N = a.thrust_coeff_N_s2 * static_thrust_units(a, w).dot(d.rotors[v].thrust_factor);
    d.wakes[v] = WakeSource{d.state[v].p_W, -(d.state[v].q_WB * Eigen::Vector3d::UnitZ()), thrust_N, a.rotor_radius_m};
  }
  for (std::size_t v = 0; v < n; ++v) {
    for (std::size_t source = 0; source < n; ++source) {
      if (source != v) d.air[v].held.wind_W_m_s += wake_velocity_W(m.config.downwash, d.wakes[source], d.state[v].p_W);
    }
  }
}

std::array<double, 5> five_deviates(NormalRng& rng) {
  std::array<double, 5> n{};
  for (double& x : n) x = rng();
  return n;
}

// Each rotor's ground effect from the height of its hub above whatever is below it.
RotorVector ground_effect_ratios(const SimModel& m, const SimData& d, int vehicle) {
  const auto i = static_cast<std::size_t>(vehicle);
  const AirframeParams& a = m.config.vehicles[i].airframe;
  const GroundEffectParams& g = m.config.ground_effect;
  const double reach_m = g.max_height_ratio * a.rotor_radius_m;
  RotorVector ratio;
  for (int r = 0; r < 4; ++r) {
    const Eigen::Vector3d hub_W = d.state[i].p_W + d.state[i].q_WB * rotor_position_B_m(a, r + 1);
    const std::optional<double> z_m = d.physics->height_above_surface_m(vehicle, hub_W, reach_m);
    ratio[r] = ground_effect_ratio(g, a.rotor_radius_m, z_m.value_or(kInfinity));
  }
  return ratio;
}

// The air each vehicle flies through over the coming tick, from the state at its start:
// the others' wakes, its turbulence (advancing its filters), its ground effect, and the
// wind field the backend evaluates.
void update_air(const SimModel& m, SimData& d) {
  const SimConfig& c = m.config;
  const std::size_t n = m.vehicles.size();
  for (std::size_t v = 0; v < n; ++v) d.air[v] = AirOverStep{{}, c.wind.any() ? &c.wind : nullptr, d.t_s};
  if (n > 1 && c.downwash.enabled) blow_wakes(m, d);
  for (std::size_t v = 0; v < n; ++v) {
    AirAtBody& held = d.air[v].held;
    if (c.wind.turbulence.enabled) {
      TurbulenceState& t = d.turbulence[v];
      held.wind_W_m_s += sample_turbulence_W(c.wind, t.filters, d.state[v].p_W, d.state[v].v_W, d.t_s, m.dt_s,
                                         five_deviates(t.rng));
    }
    if (c.ground_effect.enabled) held.thrust_ratio = ground_effect_ratios(m, d, static_cast<int>(v));
    d.wind_W_m_s[v] = d.air[v].at(d.state[v].p_W, 0.0).wind_W_m_s;
  }
}

// One vehicle's view of the world for its rangefinder.
class VehicleRays final : public RayCaster {
 public:
  VehicleRays(const PhysicsBackend& physics, int vehicle) : physics_(physics), vehicle_(vehicle) {}
  std::optional<double> cast_ray_m(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W) const override {
    return physics_.cast_ray_m(vehicle_, from_W, to_W);
  }

 private:
  const PhysicsBackend& physics_;
  int vehicle_;
};

std::vector<InitialCondition> initial_conditions(const SimModel& m, const ResetOptions& options) {
  if (options.initial.empty()) {
    std::vector<InitialCondition> out;
    for (const VehicleConfig& v : m.config.vehicles) out.push_back(v.initial);
    return out;
  }
  if (options.initial.size() != m.vehicles.size()) {
    throw ConfigError(FieldPath() / "initial", "needs one initial condition per vehicle (" + std::to_string(m.vehicles.size()) +
                                     ", got " + std::to_string(options.initial.size()) + ")");
  }
  std::vector<InitialCondition> out = options.initial;
  for (std::size_t v = 0; v < out.size(); ++v) {
    try {
      validate_initial(out[v]);
    } catch (const ConfigError& e) {
      throw e.prefixed((FieldPath() / "vehicles")[v]);
    }
    out[v].state.q_WB.normalize();
  }
  return out;
}

// A full, rested battery's open-circuit voltage, or the bench supply's.
PowerState initial_power(const AirframeParams& a) {
  PowerState p;
  if (a.battery) {
    p.battery.soc = a.battery->initial_soc;
    p.supply_V = open_circuit_voltage_V(*a.battery, p.battery.soc);
  } else if (a.motor.electric) {
    p.supply_V = a.motor.electric->supply_voltage_V;
  }
  return p;
}

// Everything but the physics back to t = 0 at these initial conditions.
void restart(const SimModel& m, SimData& d, const std::vector<InitialCondition>& initial, std::uint64_t seed) {
  d.tick = 0;
  d.t_s = 0.0;
  d.status = {};
  d.state.clear();
  d.sensor_state.clear();
  d.estimate.clear();
  for (std::size_t v = 0; v < initial.size(); ++v) {
    const SensorsConfig& sensors = m.config.vehicles[v].sensors;
    d.state.push_back(initial[v].state);
    d.sensor_state.emplace_back(sensors, seed, static_cast<int>(v));
    // A filter only for the vehicles that fly on it; the others keep an empty slot.
    const bool on_estimate = m.config.vehicles[v].measurement == MeasurementSource::estimate;
    d.estimate.push_back(on_estimate ? start_estimate(m.vehicles[v].estimator, sensors, initial[v].state, seed,
                                                      static_cast<int>(v))
                                     : VehicleEstimate{});
  }
  const std::size_t n = initial.size();
  d.a_W_m_s2.assign(n, Eigen::Vector3d::Zero());
  d.w_rad_s.clear();
  for (const InitialCondition& ic : initial) d.w_rad_s.push_back(ic.rotor_speeds_rad_s);
  d.w_cmd_rad_s = d.w_rad_s;
  d.command.assign(n, CommandKind::rotor_speeds);
  d.U.assign(n, ControlInput::Zero());
  d.reference.assign(n, Reference{});
  d.commanded.assign(n, AttitudeCommand{});
  d.sensors.assign(n, SensorReadings{});
  d.rotors.assign(n, RotorState{});
  d.air.assign(n, AirOverStep{});
  d.wind_W_m_s.assign(n, Eigen::Vector3d::Zero());
  d.wakes.assign(n, WakeSource{});
  d.turbulence.clear();
  for (std::size_t v = 0; v < n && m.config.wind.turbulence.enabled; ++v) {
    // Stationary from t = 0, at the time scales of the initial state.
    TurbulenceState& t = d.turbulence.emplace_back(seed, static_cast<int>(v));
    const RigidBodyState& s = d.state[v];
    t.filters = stationary_dryden(dryden_time_scales_s(m.config.wind, s.p_W, s.v_W, 0.0), five_deviates(t.rng));
  }
  d.power.clear();
  for (std::size_t v = 0; v < n; ++v) d.power.push_back(initial_power(m.config.vehicles[v].airframe));
  d.odometer.clear();
  for (std::size_t v = 0; v < n; ++v) d.odometer.push_back({initial[v].state.p_W, 0.0});
  d.faults.assign(m.config.faults.size(), FaultState{});
  d.faults_active.assign(n, 0);
  d.contacts.clear();
  d.previous_contacts.clear();
}

}  // namespace

TurbulenceState::TurbulenceState(std::uint64_t seed, int vehicle)
    : rng(splitmix64(seed, (std::uint64_t{1} << 40) + static_cast<std::uint64_t>(vehicle))) {}

const std::string& SimModel::body_name(int id) const {
  static const std::string ground = kGroundName;
  const auto obstacles = static_cast<int>(config.world.obstacles.size());
  if (id == 0) return ground;
  if (id <= obstacles) return config.world.obstacles[static_cast<std::size_t>(id - 1)].name;
  return config.vehicles.at(static_cast<std::size_t>(id - obstacles - 1)).name;
}

void describe(Binder& b, DivergenceLimits& l) {
  b(l.max_position_m, {"max_position_m", "m", kPositive, "|p_W| beyond this is a runaway"});
  b(l.max_body_rate_rad_s, {"max_body_rate_rad_s", "rad/s", kPositive, "|w_B| beyond this is a runaway"});
}

SimModel make_model(const SimConfig& config) {
  validate_config(config);
  SimModel m;
  m.config = config;
  m.config.wind.ground_height_m = config.world.ground.height_m;
  for (VehicleConfig& v : m.config.vehicles) v.initial.state.q_WB.normalize();
  m.dt_s = 1.0 / config.physics_rate_hz;
  m.control_period_ticks = period_ticks(config.physics_rate_hz, config.control_rate_hz, FieldPath() / "control_rate_hz");
  for (std::size_t v = 0; v < config.vehicles.size(); ++v) m.vehicles.push_back(vehicle_constants(config, v, m.dt_s));
  for (const Obstacle& o : config.world.obstacles) {
    const auto* mesh = std::get_if<MeshShape>(&o.shape);
    m.obstacle_meshes.push_back(mesh ? load_scaled(mesh->file, mesh->scale) : nullptr);
  }
  if (config.backend == Backend::bullet) {
    if (config.world.ground.enabled) validate_ground_extent(m);
    m.collision = make_collision_assets(physics_setup(m));
  }
  if (m.vehicle_count() > 1) require_vehicles_apart(m);
  return m;
}

bool has_wind(const SimModel& m) {
  return m.config.wind.any() || (m.vehicle_count() > 1 && m.config.downwash.enabled);
}

std::int64_t ticks_in(const SimModel& model, double duration_s) {
  const double ticks = std::round(duration_s / model.dt_s);
  return ticks >= kMaxTicks ? static_cast<std::int64_t>(kMaxTicks) : std::llround(std::max(ticks, 0.0));
}

SimData::SimData(const SimModel& model) : physics(make_backend(model)) {
  restart(model, *this, initial_conditions(model, {}), model.config.seed);
}

SimData::SimData(SimData&&) noexcept = default;
SimData& SimData::operator=(SimData&&) noexcept = default;
SimData::~SimData() = default;

void reset(const SimModel& m, SimData& d, const ResetOptions& options) {
  const std::vector<InitialCondition> initial = initial_conditions(m, options);
  restart(m, d, initial, options.seed.value_or(m.config.seed));
  d.physics->reset(d.state);
  d.observers.restart(m, d);
}

void set_state(const SimModel&, SimData& d, int vehicle, const RigidBodyState& state) {
  InitialCondition ic{state, d.w_rad_s.at(static_cast<std::size_t>(vehicle))};
  try {
    validate_initial(ic);
  } catch (const ConfigError& e) {
    throw e.prefixed((FieldPath() / "vehicles")[static_cast<std::size_t>(vehicle)]);
  }
  ic.state.q_WB.normalize();
  d.state[static_cast<std::size_t>(vehicle)] = ic.state;
  d.physics->set_state(vehicle, ic.state);
  std::erase_if(d.contacts, [&](const ContactEvent& e) { return e.vehicle == vehicle || e.other_vehicle == vehicle; });
}

namespace {

// Feeds vehicle v's filter this tick's readings; a filter that diverged stops the run.
void estimate(const SimModel& m, SimData& d, int v) {
  const auto i = static_cast<std::size_t>(v);
  VehicleEstimate& e = d.estimate[i];
  run_estimator(m.vehicles[i].estimator, m.config.vehicles[i].sensors.estimator, d.sensors[i], d.tick, d.t_s,
                m.config.world.g_W_m_s2, m.config.site, e);
  if (!e.ekf.diverged || d.status.reason != StopReason::none) return;
  d.status = {StopReason::diverged, d.t_s,
              about(m, v) + "the estimator diverged (position std " + number(ekf_position_std_m(e.ekf)) + " m)"};
}

// The battery gives the motors' power over the tick, taken at its middle (the speeds run
// linearly over it); its loaded voltage over the tick is what the ESCs see next tick. A
// spent battery stops the run.
void draw_power(const SimModel& m, SimData& d, int v) {
  const auto i = static_cast<std::size_t>(v);
  const AirframeParams& a = m.config.vehicles[i].airframe;
  PowerState& p = d.power[i];
  // A failed cell's pack, and the charge a capacity loss takes as it begins (engine/faults.hpp).
  const std::vector<int>& faults = m.vehicles[i].faults;
  const std::optional<BatteryParams> broken =
      faults.empty() ? std::nullopt : faulted_battery(*a.battery, m.config.faults, faults, d.faults);
  const BatteryParams& battery = broken ? *broken : *a.battery;
  if (!faults.empty()) p.battery.soc *= charge_kept(m.config.faults, faults, d.faults, d.t_s);
  const RotorState& r = d.rotors[i];
  const double power_W = motor_power_W(a, r.w_rad_s + 0.5 * m.dt_s * r.wdot_rad_s2, r.wdot_rad_s2);
  const BatteryStep s = step_battery_power(battery, p.battery, power_W, m.dt_s, m.vehicles[i].battery_rc_decay);
  p.battery = s.state;
  p.current_A = s.current_A;
  p.supply_V = s.voltage_V;
  if (!s.depleted || d.status.reason != StopReason::none) return;
  d.status = {StopReason::battery_depleted, d.t_s + m.dt_s,
              about(m, v) + "battery depleted (" + number(p.supply_V) + " V loaded, state of charge " +
                  number(s.state.soc) + ", " + number(power_W) + " W drawn)"};
}

}  // namespace

void sense(const SimModel& m, SimData& d) {
  const SimConfig& c = m.config;
  for (int v = 0; v < m.vehicle_count(); ++v) {
    const auto i = static_cast<std::size_t>(v);
    SensorInput now{d.tick, d.t_s, &d.state[i], d.a_W_m_s2[i], c.world.g_W_m_s2, &c.site};
    const auto sample = [&] {
      sample_sensors(c.vehicles[i].sensors, m.vehicles[i].sensor_periods, now, VehicleRays(*d.physics, v),
                     d.sensor_state[i], d.sensors[i]);
    };
    // The tick's faults start and end here, before anything samples or acts.
    const std::vector<int>& faults = m.vehicles[i].faults;
    if (faults.empty()) {
      sample();
    } else {
      update_faults(c.faults, faults, d.t_s, d.state[i], d.w_rad_s[i], d.odometer[i], d.faults);
      d.faults_active[i] = active_fault_mask(d.faults, faults);
      const SensorFaults broken = sensor_faults(c.faults, faults, d.faults, d.t_s);
      now.faults = &broken;
      sample();
    }
    if (c.vehicles[i].measurement == MeasurementSource::estimate) estimate(m, d, v);
  }
}

FlightMeasurement measurement(const SimModel& m, const SimData& d, int vehicle) {
  const auto i = static_cast<std::size_t>(vehicle);
  if (m.config.vehicles[i].measurement == MeasurementSource::estimate) {
    return estimate_measurement(d.estimate[i], d.sensors[i], d.t_s);
  }
  return assemble_measurement(m.config.vehicles[i].measurement, d.sensors[i], d.t_s);
}

void act(const SimModel& m, SimData& d) {
  if (d.status.reason != StopReason::none) {
    if (flight_ended(d.status.reason) || d.status.reason == StopReason::controller_lost) return;
    d.status = {};  // a run that reached its duration or a stop request goes on
  }
  const std::size_t n = m.vehicles.size();
  for (std::size_t v = 0; v < n; ++v) {
    if (d.command[v] == CommandKind::control_input) d.w_cmd_rad_s[v] = mix(m.vehicles[v].mixer, d.U[v]).w_cmd_rad_s;
    const AirframeParams& airframe = m.config.vehicles[v].airframe;
    // The motors and propellers as the rotor faults leave them (engine/faults.hpp); the
    // command stays what the controller asked for.
    const RotorFaults broken = m.vehicles[v].faults.empty()
                                   ? RotorFaults{d.w_cmd_rad_s[v], RotorVector::Ones()}
                                   : rotor_faults(m.config.faults, m.vehicles[v].faults, d.faults, d.w_cmd_rad_s[v]);
    const MotorStep motor = step_motors(airframe, d.w_rad_s[v], broken.w_drive_rad_s, m.dt_s,
                                        m.vehicles[v].motor_decay, d.power[v].supply_V);
    // Over the tick the rotor speeds run linearly from w(t) to w(t + dt).
    d.rotors[v] = RotorState{d.w_rad_s[v], motor.wdot_rad_s2, broken.thrust_factor};
    d.w_rad_s[v] = motor.w_rad_s;
    d.power[v].throttle = motor.throttle;
    if (airframe.battery) draw_power(m, d, static_cast<int>(v));
  }
  if (has_wind(m) || m.config.ground_effect.enabled) update_air(m, d);
  d.physics->step(d.rotors, d.air, m.dt_s);
  for (std::size_t v = 0; v < n; ++v) {
    const Eigen::Vector3d v_before_W = d.state[v].v_W;
    d.state[v] = d.physics->state(static_cast<int>(v));
    d.a_W_m_s2[v] = (d.state[v].v_W - v_before_W) / m.dt_s;
  }
  ++d.tick;
  d.t_s = static_cast<double>(d.tick) * m.dt_s;
  const bool contacts_changed = update_contacts(m, d, d.previous_contacts);
  for (int v = 0; v < m.vehicle_count(); ++v) check_divergence(m, d, v);
  d.observers.after_tick(m, d, d.tick, contacts_changed);
}

void step(const SimModel& m, SimData& d) {
  sense(m, d);
  act(m, d);
}

}  // namespace quadsim
