#include "engine/sim.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include "engine/physics.hpp"
#include "models/mixer.hpp"
#include "models/motor.hpp"

namespace quadsim {

namespace {

[[noreturn]] void reject(const std::string& field, const std::string& why) {
  throw std::invalid_argument("sim config: " + field + " " + why);
}

void require_positive(double value, const std::string& field) {
  if (!(std::isfinite(value) && value > 0.0)) {
    std::ostringstream why;
    why << "must be finite and > 0 (got " << value << ")";
    reject(field, why.str());
  }
}

// A rate as a whole number of physics ticks.
int period_ticks(double physics_rate_hz, double rate_hz, const std::string& field) {
  require_positive(rate_hz, field);
  const double ratio = physics_rate_hz / rate_hz;
  const double ticks = std::round(ratio);
  if (ticks < 1.0 || std::abs(ratio - ticks) > 1e-9 * ratio) {
    std::ostringstream why;
    why << "must divide the physics rate " << physics_rate_hz << " Hz (got " << rate_hz << " Hz)";
    reject(field, why.str());
  }
  return static_cast<int>(ticks);
}

void validate_material(const Material& m, const std::string& field) {
  if (!(std::isfinite(m.friction) && m.friction >= 0.0)) reject(field + ".friction", "must be finite and >= 0");
  if (!(std::isfinite(m.restitution) && m.restitution >= 0.0 && m.restitution <= 1.0)) {
    reject(field + ".restitution", "must be in [0, 1]");
  }
}

void validate_shape(const ObstacleShape& shape, const std::string& field) {
  std::visit(
      [&](const auto& s) {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, BoxShape>) {
          for (int i = 0; i < 3; ++i) require_positive(s.half_extents_m[i], field + ".half_extents_m");
        } else if constexpr (std::is_same_v<S, SphereShape>) {
          require_positive(s.radius_m, field + ".radius_m");
        } else if constexpr (std::is_same_v<S, MeshShape>) {
          require_positive(s.scale, field + ".scale");
        } else {
          require_positive(s.radius_m, field + ".radius_m");
          require_positive(s.half_height_m, field + ".half_height_m");
        }
      },
      shape);
}

void validate_world(const WorldDesc& w) {
  if (!w.g_W_m_s2.allFinite()) reject("world.g_W_m_s2", "must be finite");
  if (!std::isfinite(w.ground.height_m)) reject("world.ground.height_m", "must be finite");
  require_positive(w.ground.half_size_m, "world.ground.half_size_m");
  validate_material(w.ground.material, "world.ground.material");
  std::set<std::string> names;
  for (std::size_t i = 0; i < w.obstacles.size(); ++i) {
    const Obstacle& o = w.obstacles[i];
    const std::string field = "world.obstacles[" + std::to_string(i) + "]";
    if (o.name.empty() || o.name == kGroundName) reject(field + ".name", "must be non-empty and not \"ground\"");
    if (!names.insert(o.name).second) reject(field + ".name", "\"" + o.name + "\" is not unique");
    if (!o.p_W_m.allFinite() || !o.q_WO.coeffs().allFinite() || o.q_WO.norm() == 0.0) {
      reject(field, "pose must be finite, with a non-zero quaternion");
    }
    validate_shape(o.shape, field + ".shape");
    validate_material(o.material, field + ".material");
  }
}

void validate_initial(const InitialCondition& ic) {
  const RigidBodyState& s = ic.state;
  if (!s.p_W.allFinite() || !s.v_W.allFinite() || !s.w_B.allFinite() || !s.q_WB.coeffs().allFinite() ||
      s.q_WB.norm() == 0.0) {
    reject("initial.state", "must be finite, with a non-zero quaternion");
  }
  if (!ic.w_rad_s.allFinite() || (ic.w_rad_s.array() < 0.0).any()) reject("initial.w_rad_s", "must be finite, >= 0");
}

MeshAsset load_scaled(const std::filesystem::path& file, double scale) {
  return load_mesh(file, static_cast<float>(scale));
}

// The ground is finite: the divergence limit must stop a run before any part of the
// vehicle can leave the ground square, or it would fall through where the ground ends.
void validate_ground_extent(const SimConfig& c, const MeshAsset& vehicle_mesh) {
  const Eigen::AlignedBox3f& box = vehicle_mesh.bounds_m;
  const double radius_m =
      box.min().cwiseAbs().cwiseMax(box.max().cwiseAbs()).cast<double>().norm() + c.vehicle.collision_margin_m;
  const double needed_m = c.limits.max_position_m + radius_m;
  if (c.world.ground.half_size_m < needed_m) {
    std::ostringstream why;
    why << "must be >= limits.max_position_m + the vehicle's radius = " << needed_m << " m (got "
        << c.world.ground.half_size_m << " m): the vehicle could leave the ground";
    reject("world.ground.half_size_m", why.str());
  }
}

}  // namespace

const std::string& SimModel::body_name(int id) const {
  static const std::string ground = kGroundName;
  return id == 0 ? ground : config.world.obstacles.at(static_cast<std::size_t>(id - 1)).name;
}

SimModel make_model(const SimConfig& config) {
  validate(config.airframe);
  require_positive(config.physics_rate_hz, "physics_rate_hz");
  validate_world(config.world);
  validate_initial(config.initial);
  const double margin_m = config.vehicle.collision_margin_m;
  if (!(margin_m > 0.0 && margin_m <= 0.005)) reject("vehicle.collision_margin_m", "must be in (0, 0.005] m");
  require_positive(config.vehicle.mesh_scale, "vehicle.mesh_scale");
  validate_material(config.vehicle.material, "vehicle.material");
  if (config.log_decimation < 1) reject("log_decimation", "must be >= 1");
  require_positive(config.limits.max_position_m, "limits.max_position_m");
  require_positive(config.limits.max_body_rate_rad_s, "limits.max_body_rate_rad_s");
  require_positive(config.sensors.rangefinder.max_range_m, "sensors.rangefinder.max_range_m");

  SimModel m;
  m.config = config;
  m.config.initial.state.q_WB.normalize();
  m.dt_s = 1.0 / config.physics_rate_hz;
  m.mixer = mixer_tables(config.airframe);
  m.motor_decay = motor_decay(config.airframe.motor, m.dt_s);
  const double f = config.physics_rate_hz;
  m.control_period_ticks = period_ticks(f, config.control_rate_hz, "control_rate_hz");
  SensorPeriods& p = m.sensor_periods;
  p.truth = period_ticks(f, config.sensors.truth.rate_hz, "sensors.truth.rate_hz");
  p.imu = period_ticks(f, config.sensors.imu.rate_hz, "sensors.imu.rate_hz");
  p.pose = period_ticks(f, config.sensors.pose.rate_hz, "sensors.pose.rate_hz");
  p.rangefinder = period_ticks(f, config.sensors.rangefinder.rate_hz, "sensors.rangefinder.rate_hz");
  const double imu_period_s = p.imu * m.dt_s;
  p.imu_white_per_density_rthz = 1.0 / std::sqrt(imu_period_s);
  p.imu_walk_per_density_rts = std::sqrt(imu_period_s);
  if (config.backend == Backend::bullet) {
    m.vehicle_mesh = load_scaled(config.vehicle.mesh_file, config.vehicle.mesh_scale);
    if (config.world.ground.enabled) validate_ground_extent(config, m.vehicle_mesh);
    for (const Obstacle& o : config.world.obstacles) {
      const auto* mesh = std::get_if<MeshShape>(&o.shape);
      m.obstacle_meshes.push_back(mesh ? load_scaled(mesh->file, mesh->scale) : MeshAsset{});
    }
  }
  return m;
}

namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};

void update_command(const SimModel& m, SimData& d, InputSource& input) {
  std::visit(Overloaded{[&](ClosedLoop& loop) {
                          if (d.tick % m.control_period_ticks != 0) return;
                          d.reference = loop.reference(d.t_s);
                          d.measurement = assemble_measurement(m.config.measurement, d.sensors, d.t_s);
                          d.U = loop.controller(d.reference, d.measurement, m.control_period_ticks * m.dt_s);
                          d.w_cmd_rad_s = mix(m.mixer, d.U).w_cmd_rad_s;
                        },
                        [&](const RotorSpeedTable& table) { d.w_cmd_rad_s = table.at(d.t_s); }},
             input);
}

bool in_contact(const std::vector<ContactEvent>& events) {
  for (const ContactEvent& e : events) {
    if (e.phase != ContactPhase::end) return true;
  }
  return false;
}

const std::string& part_name(const SimModel& m, int part) {
  static const std::string none;
  const bool valid = part >= 0 && static_cast<std::size_t>(part) < m.vehicle_mesh.parts.size();
  return valid ? m.vehicle_mesh.parts[static_cast<std::size_t>(part)].name : none;
}

// Element n of events, appended if need be, and n advanced. Assigning to a kept element
// reuses its strings' buffers.
ContactEvent& next_event(std::vector<ContactEvent>& events, std::size_t& n) {
  if (n == events.size()) events.emplace_back();
  return events[n++];
}

// Pairs touching now begin or persist; pairs that touched last tick and no longer do end.
// This tick's and last tick's events swap buffers and are overwritten in place, so that
// a steady contact allocates nothing.
void update_contacts(const SimModel& m, SimData& d) {
  std::swap(d.contacts, d.previous_contacts);
  const std::vector<ContactEvent>& previous = d.previous_contacts;
  std::vector<ContactEvent>& events = d.contacts;
  const auto touched_before = [&](const std::string& name) {
    for (const ContactEvent& e : previous) {
      if (e.phase != ContactPhase::end && e.other == name) return true;
    }
    return false;
  };
  std::size_t n = 0;
  for (const ContactSample& s : d.physics->touching()) {
    ContactEvent& e = next_event(events, n);
    e.t_s = d.t_s;
    e.other = m.body_name(s.other_id);
    e.phase = touched_before(e.other) ? ContactPhase::persist : ContactPhase::begin;
    e.part = part_name(m, s.part);
    e.p_W_m = s.p_W_m;
    e.n_W = s.n_W;
    e.normal_impulse_N_s = s.normal_impulse_N_s;
    e.relative_speed_m_s = s.relative_speed_m_s;
  }
  const std::size_t touching = n;
  for (const ContactEvent& e : previous) {
    if (e.phase == ContactPhase::end) continue;
    bool still = false;
    for (std::size_t k = 0; k < touching; ++k) still = still || events[k].other == e.other;
    if (still) continue;
    ContactEvent& ended = next_event(events, n);
    ended = e;
    ended.phase = ContactPhase::end;
    ended.t_s = d.t_s;
  }
  events.resize(n);
  for (const ContactEvent& e : events) {
    if (e.phase == ContactPhase::persist) continue;
    d.contact_history.push_back(e);
    if (e.phase == ContactPhase::begin && m.config.stop_on_first_contact && d.status.reason == StopReason::none) {
      d.status = {StopReason::contact, d.t_s, "contact with " + e.other + " (" + e.part + ")"};
    }
  }
}

bool within_limits(const RigidBodyState& s, const DivergenceLimits& limits) {
  return s.p_W.allFinite() && s.v_W.allFinite() && s.q_WB.coeffs().allFinite() && s.w_B.allFinite() &&
         s.p_W.norm() <= limits.max_position_m && s.w_B.norm() <= limits.max_body_rate_rad_s;
}

void check_divergence(const SimModel& m, SimData& d) {
  // Tested first so that a normal tick builds no message (a string stream costs more
  // than all the rest of the engine's own per-tick work).
  const DivergenceLimits& limits = m.config.limits;
  if (within_limits(d.state, limits)) return;
  const RigidBodyState& s = d.state;
  std::ostringstream why;
  if (!s.p_W.allFinite() || !s.v_W.allFinite() || !s.q_WB.coeffs().allFinite() || !s.w_B.allFinite()) {
    why << "non-finite state";
  } else if (s.p_W.norm() > limits.max_position_m) {
    why << "|p_W| = " << s.p_W.norm() << " m exceeds " << limits.max_position_m << " m";
  } else {
    why << "|w_B| = " << s.w_B.norm() << " rad/s exceeds " << limits.max_body_rate_rad_s << " rad/s";
  }
  d.status = {StopReason::diverged, d.t_s, why.str()};
}

void record(SimData& d) {
  d.log.push_back({d.t_s, d.state, euler_from_rotation(d.state.q_WB.toRotationMatrix()), d.w_rad_s, d.w_cmd_rad_s, d.U,
                   d.reference, in_contact(d.contacts)});
}

// The log's size at end_tick is known: one allocation, instead of doublings that copy the
// rows and fault in fresh pages each time. Capped (2^20 rows, 336 MiB of address space,
// only touched as it fills) so that a very long run that a stop flag will end cannot fail
// here; never below doubling, so that many short run() calls stay amortised O(1) a row.
void reserve_log(const SimModel& m, SimData& d, std::int64_t end_tick) {
  constexpr std::int64_t kMaxReservedRows = std::int64_t{1} << 20;
  const std::int64_t rows_left = std::max<std::int64_t>(end_tick - d.tick, 0) / m.config.log_decimation + 1;
  const std::size_t needed = d.log.size() + static_cast<std::size_t>(std::min(rows_left, kMaxReservedRows));
  if (needed > d.log.capacity()) d.log.reserve(std::max(needed, 2 * d.log.capacity()));
}

std::unique_ptr<PhysicsBackend> make_backend(const SimModel& m) {
  return m.config.backend == Backend::bullet ? make_bullet_backend(m) : make_analytical_backend(m);
}

}  // namespace

SimData::SimData(const SimModel& model)
    : state(model.config.initial.state),
      w_rad_s(model.config.initial.w_rad_s),
      w_cmd_rad_s(model.config.initial.w_rad_s),
      sensor_state(model.config.seed),
      physics(make_backend(model)) {
  record(*this);
}

SimData::SimData(SimData&&) noexcept = default;
SimData& SimData::operator=(SimData&&) noexcept = default;
SimData::~SimData() = default;

void step(const SimModel& m, SimData& d, InputSource& input) {
  if (d.status.reason != StopReason::none) return;
  const SimConfig& c = m.config;
  const SensorInput now{d.tick, d.t_s, &d.state, d.a_W_m_s2, c.world.g_W_m_s2};
  sample_sensors(c.sensors, m.sensor_periods, now, *d.physics, d.sensor_state, d.sensors);
  update_command(m, d, input);
  const MotorStep motor = step_motors(c.airframe.motor, d.w_rad_s, d.w_cmd_rad_s, m.dt_s, m.motor_decay);
  // Over the tick the rotor speeds run linearly from w(t) to w(t + dt).
  d.physics->step(RotorState{d.w_rad_s, motor.wdot_rad_s2}, m.dt_s);

  const Eigen::Vector3d v_before_W = d.state.v_W;
  d.state = d.physics->state();
  d.a_W_m_s2 = (d.state.v_W - v_before_W) / m.dt_s;
  d.w_rad_s = motor.w_rad_s;
  ++d.tick;
  d.t_s = static_cast<double>(d.tick) * m.dt_s;
  update_contacts(m, d);
  check_divergence(m, d);
  if (d.tick % c.log_decimation == 0) record(d);
}

const RunStatus& run(const SimModel& m, SimData& d, InputSource& input, const RunOptions& options) {
  // Reaching a duration or a stop request is not sticky: run may be called again to go on.
  if (d.status.reason == StopReason::duration || d.status.reason == StopReason::stop_requested) d.status = {};
  const auto end_tick = static_cast<std::int64_t>(std::llround(options.duration_s / m.dt_s));
  reserve_log(m, d, end_tick);
  while (d.status.reason == StopReason::none) {
    if (options.stop_flag && options.stop_flag->load(std::memory_order_relaxed)) {
      d.status = {StopReason::stop_requested, d.t_s, "stop requested"};
    } else if (d.tick >= end_tick) {
      d.status = {StopReason::duration, d.t_s, "duration reached"};
    } else {
      step(m, d, input);
    }
  }
  return d.status;
}

}  // namespace quadsim
