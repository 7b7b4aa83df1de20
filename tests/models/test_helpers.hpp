#pragma once
// Shared fixtures for the models tests: parameter sets and simple integration loops.

#include <Eigen/Core>
#include <functional>

#include "quadsim/models/airframe.hpp"
#include "quadsim/models/force_model.hpp"
#include "quadsim/models/newton_euler.hpp"

namespace quadsim::test {

inline const Eigen::Vector3d kGravity_W(0.0, 0.0, -9.81);
inline const Eigen::Vector3d kNoGravity_W = Eigen::Vector3d::Zero();

// The default airframe without drag, for closed forms that assume none.
inline AirframeParams dragless() {
  AirframeParams p = luukkonen2011();
  p.linear_drag_kg_s.setZero();
  return p;
}

// An airframe with three distinct principal moments, for torque-free tumbling.
inline AirframeParams asymmetric() {
  AirframeParams p = dragless();
  p.inertia_kg_m2 = Eigen::Vector3d(4.0e-3, 6.0e-3, 9.0e-3);
  return p;
}

// Rotor speeds as a function of time [s]; returns speeds and accelerations at t.
using RotorProfile = std::function<RotorState(double t_s)>;

inline RotorProfile constant_rotors(const RotorVector& w_rad_s) {
  return [w_rad_s](double) { return RotorState{w_rad_s, RotorVector::Zero()}; };
}

// Integrates Newton-Euler for n steps of dt, calling observe(t, state) after each.
template <class Observer>
RigidBodyState fly_newton_euler(const AirframeParams& p, const Eigen::Vector3d& g_W, RigidBodyState s,
                                const RotorProfile& rotors, double dt, int n, Observer observe) {
  for (int i = 0; i < n; ++i) {
    s = newton_euler::step(p, g_W, s, rotors(i * dt), dt, AirOverStep{});
    observe((i + 1) * dt, s);
  }
  return s;
}

inline RigidBodyState fly_newton_euler(const AirframeParams& p, const Eigen::Vector3d& g_W, RigidBodyState s,
                                       const RotorProfile& rotors, double dt, int n) {
  return fly_newton_euler(p, g_W, s, rotors, dt, n, [](double, const RigidBodyState&) {});
}

}  // namespace quadsim::test
