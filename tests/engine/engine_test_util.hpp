#pragma once
// Shared set-ups for the engine tests: configs, constant inputs and log helpers.

#include <cstdint>
#include <cstring>
#include <span>

#include "engine/mesh.hpp"
#include "engine/sim.hpp"
#include "models/airframe.hpp"

namespace quadsim::test {

inline double gravity_m_s2(const SimConfig& c) { return -c.world.g_W_m_s2.z(); }

inline double hover_speed_rad_s(const SimConfig& c) { return hover_rotor_speed_rad_s(c.airframe, gravity_m_s2(c)); }

// Level, at rest, at p_W; the default world (ground at z = 0).
inline SimConfig config_at(const Eigen::Vector3d& p_W, Backend backend = Backend::bullet) {
  SimConfig c;
  c.backend = backend;
  c.initial.state.p_W = p_W;
  return c;
}

// Rotors spinning at, and commanded to, the hover speed.
inline RotorSpeedTable hover_input(SimConfig& c) {
  const RotorVector w = RotorVector::Constant(hover_speed_rad_s(c));
  c.initial.w_rad_s = w;
  return RotorSpeedTable({{0.0, w}});
}

inline RotorSpeedTable motors_off() { return RotorSpeedTable({{0.0, RotorVector::Zero()}}); }

struct Run {
  SimModel model;
  SimData data;
};

inline Run run_for(const SimConfig& c, InputSource input, double duration_s) {
  SimModel model = make_model(c);
  SimData data(model);
  run(model, data, input, {.duration_s = duration_s});
  return {std::move(model), std::move(data)};
}

// Height of the body origin when the vehicle rests level on flat ground: its lowest mesh
// point plus the hull margin, which Bullet adds outside every hull.
inline double rest_height_m(const SimConfig& c) {
  const MeshAsset mesh = load_mesh(c.vehicle.mesh_file, static_cast<float>(c.vehicle.mesh_scale));
  return -static_cast<double>(mesh.bounds_m.min().z()) + c.vehicle.collision_margin_m;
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
