#pragma once
// Shared set-ups for the engine tests: configs, constant inputs, recorded runs and hashes.

#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "quadsim/engine/input.hpp"
#include "quadsim/engine/recorder.hpp"
#include "quadsim/engine/sim.hpp"
#include "quadsim/models/airframe.hpp"
#include "quadsim/world/mesh.hpp"

namespace quadsim::test {

// The message make_model throws for this config, or "" if it builds.
inline std::string error_of(const SimConfig& c) {
  try {
    make_model(c);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// The one vehicle of a one-vehicle config.
inline VehicleConfig& vehicle(SimConfig& c) { return c.vehicles.front(); }
inline const VehicleConfig& vehicle(const SimConfig& c) { return c.vehicles.front(); }

inline double gravity_m_s2(const SimConfig& c) { return -c.world.g_W_m_s2.z(); }

inline double hover_speed_rad_s(const SimConfig& c) {
  return hover_rotor_speed_rad_s(vehicle(c).airframe, gravity_m_s2(c));
}

// Level, at rest, at p_W; the default world (ground at z = 0).
inline SimConfig config_at(const Eigen::Vector3d& p_W, Backend backend = Backend::bullet) {
  SimConfig c;
  c.backend = backend;
  vehicle(c).initial.state.p_W = p_W;
  return c;
}

// Rotors spinning at, and commanded to, the hover speed.
inline RotorSpeedTable hover_input(SimConfig& c) {
  const RotorVector w = RotorVector::Constant(hover_speed_rad_s(c));
  vehicle(c).initial.rotor_speeds_rad_s = w;
  return RotorSpeedTable({{0.0, w}});
}

inline RotorSpeedTable motors_off() { return RotorSpeedTable({{0.0, RotorVector::Zero()}}); }

// Every begin and end event of a run.
class ContactHistory final : public Observer {
 public:
  std::int64_t observe(const SimModel&, const SimData&) override { return kNeverTick; }
  void observe_contacts(const SimModel&, const SimData& data) override {
    for (const ContactEvent& e : data.contacts) {
      if (e.phase != ContactPhase::persist) events.push_back(e);
    }
  }
  std::vector<ContactEvent> events;
};

struct Run {
  SimModel model;
  SimData data;
  std::vector<LogRow> log;             // vehicle 0, every log_every-th tick and t = 0
  std::vector<ContactEvent> contacts;  // every begin and end
};

// Runs one vehicle's input for duration_s, recording every log_every-th tick.
inline Run run_for(const SimConfig& c, InputSource input, double duration_s, int log_every = 1) {
  SimModel model = make_model(c);
  SimData data(model);
  RowBuffer rows;
  Recorder recorder(log_every, {&rows});
  ContactHistory contacts;
  attach(model, data, recorder);
  attach(model, data, contacts);
  run(model, data, std::span(&input, 1), {.duration_s = duration_s});
  data.observers.detach(recorder);
  data.observers.detach(contacts);
  const std::span<const LogRow> log = rows.rows(0);
  return {std::move(model), std::move(data), {log.begin(), log.end()}, std::move(contacts.events)};
}

// Height of the body origin when the vehicle rests level on flat ground: its lowest mesh
// point plus the hull margin, which Bullet adds outside every hull.
inline double rest_height_m(const SimConfig& c) {
  const VehicleDesc& v = vehicle(c).vehicle;
  const MeshAsset mesh = load_mesh(v.mesh_file, static_cast<float>(v.mesh_scale));
  return -static_cast<double>(mesh.bounds_m.min().z()) + v.collision_margin_m;
}

// FNV-1a over the bit patterns of every logged number.
inline std::uint64_t hash_log(std::span<const LogRow> log) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  const auto add = [&](double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    for (int i = 0; i < 8; ++i) {
      h ^= (bits >> (8 * i)) & 0xffu;
      h *= 0x100000001b3ull;
    }
  };
  const auto add_all = [&](const auto& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) add(v[i]);
  };
  for (const LogRow& r : log) {
    add(r.t_s);
    add_all(r.state.p_W);
    add_all(r.state.v_W);
    add_all(r.state.q_WB.coeffs());
    add_all(r.state.w_B);
    add_all(r.w_rad_s);
    add_all(r.w_cmd_rad_s);
    add_all(r.U);
    add(r.in_contact ? 1.0 : 0.0);
  }
  return h;
}

}  // namespace quadsim::test
